#include "lagrangian/spectral_grid.h"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace parallax::lagrangian {

namespace {

constexpr double pi = std::numbers::pi;

// The periodic cardinal function of node 0 of n equispaced nodes on a period `length`, and its
// derivative, at offset x (for even n the Nyquist mode enters as a cosine, whose derivative at the
// nodes vanishes, as in the differentiation matrix).
std::pair<double, double> cardinal(int n, double length, double x) {
  const double th = pi * x / length, s = std::sin(th), c = std::cos(th);
  const double sn = std::sin(n * th), cn = std::cos(n * th);
  if (std::abs(s) < 1e-9) return {n % 2 ? c * cn : cn, 0.0};
  const double k = pi / length;
  if (n % 2) return {sn / (n * s), k * (n * cn * s - sn * c) / (n * s * s)};
  return {sn * c / (n * s), k * (n * cn * c / s - sn / (s * s)) / n};
}

// The Gauss points of n rows on [-1, 1], ascending, with their quadrature weights (for the
// Chebyshev points the weights of the plain integral, not of the Chebyshev weight function).
std::vector<std::pair<double, double>> gauss_rows(int n, RowPoints rows) {
  std::vector<std::pair<double, double>> out;
  for (int m = 0; m < n; ++m) {
    if (rows == RowPoints::chebyshev) {
      const double s = -std::cos(pi * (m + 0.5) / n);
      out.emplace_back(s, pi / n * std::sqrt(1.0 - s * s));
      continue;
    }
    // Newton on P_n from the Chebyshev point (Tricomi's start), P_n by its recurrence.
    double s = -std::cos(pi * (m + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = s;
      for (int l = 2; l <= n; ++l) {
        const double p2 = ((2.0 * l - 1.0) * s * p1 - (l - 1.0) * p0) / l;
        p0 = p1, p1 = p2;
      }
      dp = n * (s * p1 - p0) / (s * s - 1.0);
      const double step = p1 / dp;
      s -= step;
      if (std::abs(step) < 1e-16) break;
    }
    out.emplace_back(s, 2.0 / ((1.0 - s * s) * dp * dp));
  }
  return out;
}

}  // namespace

SpectralGrid::SpectralGrid(int na, int nb, double a0, double length_a, double depth, RowPoints rows,
                           bool dealias)
    : na_(na),
      nb_(nb),
      a0_(a0),
      length_a_(length_a),
      depth_(depth),
      dealias_(dealias),
      rows_(rows) {
  const int r = nb + 1;
  for (int j = 0; j < r; ++j) {
    s_.push_back(-std::cos(pi * j / nb));
    b_.push_back(-depth + 0.5 * depth * (s_.back() + 1.0));
    wb_.push_back((j % 2 ? -1.0 : 1.0) * (j == 0 || j == nb ? 0.5 : 1.0));
  }
  mi_.setZero(nb, r);
  const auto points = gauss_rows(nb, rows);
  for (int m = 0; m < nb; ++m) {
    const auto [s, w] = points[m];
    bg_.push_back(-depth + 0.5 * depth * (s + 1.0));
    wg_.push_back(w * 0.5 * depth);
    for (int j = 0; j < r; ++j) mi_(m, j) = wb_[j] / (s - s_[j]);
    mi_.row(m) /= mi_.row(m).sum();
  }
  dl_.setZero(r, r);
  for (int i = 0; i < r; ++i) {
    for (int j = 0; j < r; ++j) {
      if (i != j) dl_(i, j) = (wb_[j] / wb_[i]) / (s_[i] - s_[j]);
    }
    dl_(i, i) = -dl_.row(i).sum();
  }
  dl_ *= 2.0 / depth;
  dg_ = mi_ * dl_;
  fa_.setZero(na, na);
  for (int i = 0; i < na; ++i) {
    for (int l = 0; l < na; ++l) {
      if (i == l) continue;
      const double th = pi * (i - l) / na, sign = (i - l) % 2 ? -1.0 : 1.0;
      fa_(i, l) = pi / length_a * sign * (na % 2 ? 1.0 / std::sin(th) : 1.0 / std::tan(th));
    }
  }
  const long nc = cell_count(), nn = node_count();
  da_full_.setZero(nc, nn);
  db_full_.setZero(nc, nn);
  for (int m = 0; m < nb; ++m) {
    for (int j = 0; j < r; ++j) {
      for (int i = 0; i < na; ++i) {
        db_full_(m * na + i, j * na + i) = dg_(m, j);
        for (int l = 0; l < na; ++l) da_full_(m * na + i, j * na + l) = mi_(m, j) * fa_(i, l);
      }
    }
  }
  if (dealias_) {
    // Odd nf >= 3 na / 2: no mode of a product of two na-mode fields folds onto the na modes.
    int nf = (3 * na + 1) / 2;
    if (nf % 2 == 0) ++nf;
    fine_.resize(nf, na);
    for (int f = 0; f < nf; ++f) {
      for (int i = 0; i < na; ++i)
        fine_(f, i) = cardinal(na, length_a, length_a * f / nf - length_a * i / na).first;
    }
    // The nf points resolve the na modes exactly: the projection back is the scaled transpose.
    coarse_ = fine_.transpose() * (static_cast<double>(na) / nf);
  }
  Eigen::MatrixXd down = dl_;
  down.row(nb).setZero();
  down(nb, nb) = 1.0;
  integrator_.compute(down);
}

Field SpectralGrid::product(const Field& f, const Field& g) const {
  if (!dealias_) return f.cwiseProduct(g);
  return (f * fine_.transpose()).cwiseProduct(g * fine_.transpose()) * coarse_.transpose();
}

Eigen::MatrixXd SpectralGrid::times(const Field& c, const Eigen::MatrixXd& op) const {
  Eigen::MatrixXd out(op.rows(), op.cols());
  for (long m = 0; m < c.rows(); ++m) {
    const auto block = op.middleRows(m * na_, na_);
    if (!dealias_) {
      out.middleRows(m * na_, na_) = c.row(m).transpose().asDiagonal() * block;
    } else {
      // The row's product as an na x na matrix first: cheaper than carrying op's columns along.
      const Eigen::VectorXd cf = fine_ * c.row(m).transpose();
      const Eigen::MatrixXd row = coarse_ * cf.asDiagonal() * fine_;
      out.middleRows(m * na_, na_) = row * block;
    }
  }
  return out;
}

double SpectralGrid::spacing() const {
  double h = length_a_ / na_;
  for (int j = 0; j < nb_; ++j) h = std::min(h, b_[j + 1] - b_[j]);
  return h;
}

Field SpectralGrid::integrate_down(const Field& g) const {
  Field rhs = g;
  rhs.row(nb_).setZero();
  return integrator_.solve(rhs);
}

SpectralGrid::Point SpectralGrid::evaluate(const Field& f, double a, double b) const {
  Eigen::VectorXd sa(na_), dsa(na_);
  for (int i = 0; i < na_; ++i) {
    const auto [v, d] = cardinal(na_, length_a_, a - this->a(i));
    sa[i] = v, dsa[i] = d;
  }
  const Eigen::VectorXd col = f * sa, dcol = f * dsa, dbcol = dl_ * col;
  // Barycentric interpolation in s = 2 (b + H) / H - 1.
  const double s = 2.0 * (b + depth_) / depth_ - 1.0;
  double num = 0, numa = 0, numb = 0, den = 0;
  for (int j = 0; j <= nb_; ++j) {
    const double ds = s - s_[j];
    if (std::abs(ds) < 1e-14) return {col[j], dcol[j], dbcol[j]};
    const double w = wb_[j] / ds;
    num += w * col[j], numa += w * dcol[j], numb += w * dbcol[j], den += w;
  }
  return {num / den, numa / den, numb / den};
}

std::complex<double> SpectralGrid::first_mode(const Eigen::RowVectorXd& row) const {
  std::complex<double> c = 0;
  const double k = 2.0 * pi / length_a_;
  for (int i = 0; i < na_; ++i) c += row[i] * std::exp(std::complex<double>(0.0, -k * a(i)));
  return 2.0 * c / static_cast<double>(na_);
}

std::string SpectralGrid::describe() const {
  return fmt::format(
      "Fourier ({} nodes) x Chebyshev–Lobatto ({} rows) labels, interior equations at the {}–Gauss "
      "points, products along a {}",
      na_, nb_ + 1, rows_ == RowPoints::legendre ? "Legendre" : "Chebyshev",
      dealias_ ? "dealiased (3/2 rule)" : "at the nodes");
}

}  // namespace parallax::lagrangian
