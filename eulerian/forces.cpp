#include "eulerian/forces.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "core/errors.h"
#include "core/parallel.h"
#include "core/scales.h"

namespace parallax::eulerian {

namespace {

constexpr double pi = std::numbers::pi;

// Cubic Lagrange weights (and their derivatives) at x on the four nodes of X around it; returns
// the first node's index.
int cubic(const std::vector<double>& X, double x, double w[4], double dw[4]) {
  const int n = static_cast<int>(X.size());
  const int m = static_cast<int>(std::upper_bound(X.begin(), X.end(), x) - X.begin()) - 1;
  const int s = std::clamp(m - 1, 0, n - 4);
  for (int k = 0; k < 4; ++k) {
    double value = 1.0, slope = 0.0;
    for (int l = 0; l < 4; ++l) {
      if (l == k) continue;
      const double inv = 1.0 / (X[s + k] - X[s + l]);
      double term = inv;
      for (int q = 0; q < 4; ++q) {
        if (q != k && q != l) term *= (x - X[s + q]) / (X[s + k] - X[s + q]);
      }
      slope += term;
      value *= (x - X[s + l]) * inv;
    }
    w[k] = value;
    dw[k] = slope;
  }
  return s;
}

// Gauss–Legendre, 3 points on [-1, 1].
const double gauss_x[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
const double gauss_w[3] = {0.5555555555555556, 0.8888888888888888, 0.5555555555555556};

}  // namespace

BodyForces::BodyForces(const Scene& scene, const Layout& layout, const Body& body,
                       double box_margin)
    : layout_(layout),
      body_(body),
      rho_(scene.fluid.density),
      nu_(scene.fluid.viscosity.value_or(0.0)) {
  if (layout.dim() != 2)
    throw InputError("forces on bodies are measured in 2D only, not yet in 3D");
  const double u = coefficient_velocity(scene), l = coefficient_length(scene);
  scale_ = 2.0 / (u * u * l);
  const Axis &ax = layout.axis(0), &ay = layout.axis(1);
  const double reach = body.radius + box_margin * 2.0 * body.radius;
  const double wake = body.radius + 3.0 * 2.0 * body.radius;  // the recirculation search
  box_ = {body.center[0] - reach, body.center[1] - reach, body.center[0] + reach,
          body.center[1] + reach};
  const int margin = 4;
  const double xs[2] = {box_[0], std::max(box_[2], body.center[0] + wake)};
  for (int a = 0; a < 2; ++a) {
    const Axis& axis = layout.axis(a);
    const double lo = a == 0 ? xs[0] : box_[1], hi = a == 0 ? xs[1] : box_[3];
    lo_[a] = std::max(axis.cell(lo) - margin, 0);
    hi_[a] = std::min(axis.cell(hi) + margin + 1, axis.n());
    // The box must leave room for the stencils inside the domain.
    const double room = axis.face(std::min(lo_[a] + margin, axis.n()));
    const double top = axis.face(std::max(hi_[a] - margin, 0));
    if (box_[a] < room || box_[a + 2] > top) {
      throw InputError(fmt::format(
          "body '{}': the momentum-balance box [{:g}, {:g}] along {} does not fit in the domain "
          "with {} cells to spare; reduce the eulerian option force_box_margin",
          body.name, box_[a], box_[a + 2], "xy"[a], margin));
    }
  }
  for (int f = 0; f < 3; ++f) {
    for (int a = 0; a < 2; ++a) {
      const Axis& axis = a == 0 ? ax : ay;
      auto& nodes = a == 0 ? nodes_x_[f] : nodes_y_[f];
      const bool faces = f == a;  // component a sits on the faces along a
      for (int i = lo_[a]; i < hi_[a] + (faces ? 1 : 0); ++i) {
        nodes.push_back(faces ? axis.face(i) : axis.centre(i));
      }
    }
    field_[f].assign(nodes_x_[f].size() * nodes_y_[f].size(), 0.0);
  }
}

namespace {

// f(i, j, n) for the window's nodes (nx x ny from `lo`) that lie in this rank's `owned` box, n
// the node's index in the window.
template <class F>
void for_owned_nodes(const IndexBox& owned, const std::array<int, 2>& lo, std::size_t nx,
                     std::size_t ny, F&& f) {
  for (std::size_t jy = 0; jy < ny; ++jy) {
    const int j = lo[1] + static_cast<int>(jy);
    if (j < owned.lo[1] || j >= owned.hi[1]) continue;
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const int i = lo[0] + static_cast<int>(ix);
      if (i >= owned.lo[0] && i < owned.hi[0]) f(i, j, ix + nx * jy);
    }
  }
}

}  // namespace

void BodyForces::gather(PetscVec u_vec, PetscVec p_vec, PetscVec phi_vec) {
  const int dim = 2;
  const std::size_t nu = field_[0].size(), nv = field_[1].size(), np = field_[2].size();
  std::vector<double> buffer(nu + nv + 2 * np, 0.0);
  {
    ReadArray u(u_vec);
    const Strides at(layout_.owned_faces());
    for (int d = 0; d < 2; ++d) {
      double* out = buffer.data() + (d == 0 ? 0 : nu);
      for_owned_nodes(layout_.owned_faces(), lo_, nodes_x_[d].size(), nodes_y_[d].size(),
                      [&](int i, int j, std::size_t n) { out[n] = u[at.at(i, j, 0) * dim + d]; });
    }
  }
  {
    ReadArray p(p_vec), phi(phi_vec);
    const Strides at(layout_.owned_cells());
    double* out_p = buffer.data() + nu + nv;
    double* out_phi = out_p + np;
    for_owned_nodes(layout_.owned_cells(), lo_, nodes_x_[2].size(), nodes_y_[2].size(),
                    [&](int i, int j, std::size_t n) {
                      out_p[n] = p[at.at(i, j, 0)];
                      out_phi[n] = phi[at.at(i, j, 0)];
                    });
  }
  MPI_Allreduce(MPI_IN_PLACE, buffer.data(), static_cast<int>(buffer.size()), MPI_DOUBLE, MPI_SUM,
                world());
  std::copy(buffer.begin(), buffer.begin() + nu, field_[0].begin());
  std::copy(buffer.begin() + nu, buffer.begin() + nu + nv, field_[1].begin());
  for (std::size_t n = 0; n < np; ++n) {
    field_[2][n] = buffer[nu + nv + n] + 0.5 * buffer[nu + nv + np + n];
  }
}

BodyForces::Sample BodyForces::interpolate(int f, double x, double y) const {
  double wx[4], dwx[4], wy[4], dwy[4];
  const int sx = cubic(nodes_x_[f], x, wx, dwx);
  const int sy = cubic(nodes_y_[f], y, wy, dwy);
  const std::size_t nx = nodes_x_[f].size();
  Sample s;
  for (int b = 0; b < 4; ++b) {
    for (int a = 0; a < 4; ++a) {
      const double v = field_[f][(sx + a) + nx * (sy + b)];
      s.value += wx[a] * wy[b] * v;
      s.dx += dwx[a] * wy[b] * v;
      s.dy += wx[a] * dwy[b] * v;
    }
  }
  return s;
}

double BodyForces::wall_spacing(double x, double y) const {
  const Axis &ax = layout_.axis(0), &ay = layout_.axis(1);
  return std::max(ax.width(ax.cell(x)), ay.width(ay.cell(y)));
}

BodyForces::Sample BodyForces::wall_fit(int f, double angle) const {
  const double nx = std::cos(angle), ny = std::sin(angle);
  const double xw = body_.center[0] + body_.radius * nx, yw = body_.center[1] + body_.radius * ny;
  // Within 3 cells, Gaussian weights of width 1.5 cells (2.5 and 4 cells were tried: worse at
  // D/16, as was leaving out the nodes within a cell of the wall).
  const double h = wall_spacing(xw, yw), reach = 3.0 * h, width = 0.5 * reach;
  // Basis 1, s, t, s^2, s t, t^2 in units of h about the wall point.
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  auto add = [&](double x, double y, double value, double weight) {
    const double s = (x - xw) / h, t = (y - yw) / h;
    Eigen::Matrix<double, 6, 1> b;
    b << 1.0, s, t, s * s, s * t, t * t;
    normal += weight * b * b.transpose();
    rhs += weight * value * b;
  };
  const auto& X = nodes_x_[f];
  const auto& Y = nodes_y_[f];
  const std::size_t i0 = std::lower_bound(X.begin(), X.end(), xw - reach) - X.begin();
  const std::size_t i1 = std::upper_bound(X.begin(), X.end(), xw + reach) - X.begin();
  const std::size_t j0 = std::lower_bound(Y.begin(), Y.end(), yw - reach) - Y.begin();
  const std::size_t j1 = std::upper_bound(Y.begin(), Y.end(), yw + reach) - Y.begin();
  const double r2 = body_.radius * body_.radius;
  for (std::size_t j = j0; j < j1; ++j) {
    for (std::size_t i = i0; i < i1; ++i) {
      const double dx = X[i] - body_.center[0], dy = Y[j] - body_.center[1];
      if (dx * dx + dy * dy <= r2) continue;  // solid
      const double ex = X[i] - xw, ey = Y[j] - yw, d2 = ex * ex + ey * ey;
      if (d2 > reach * reach) continue;
      add(X[i], Y[j], field_[f][i + X.size() * j], std::exp(-d2 / (width * width)));
    }
  }
  if (f < 2) {
    // No slip: the velocity vanishes on the wall arc within the reach.
    const int n = 6;
    for (int k = -n; k <= n; ++k) {
      const double a = angle + k * (reach / n) / body_.radius;
      const double x = body_.center[0] + body_.radius * std::cos(a),
                   y = body_.center[1] + body_.radius * std::sin(a);
      const double ex = x - xw, ey = y - yw;
      add(x, y, 0.0, std::exp(-(ex * ex + ey * ey) / (width * width)));
    }
  }
  const Eigen::Matrix<double, 6, 1> c = normal.ldlt().solve(rhs);
  Sample out;
  out.value = c[0];
  out.dx = c[1] / h;
  out.dy = c[2] / h;
  return out;
}

double BodyForces::box_momentum(int d) const {
  const Axis &ax = layout_.axis(0), &ay = layout_.axis(1);
  auto overlap = [](double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
  };
  const std::size_t nx = nodes_x_[d].size(), ny = nodes_y_[d].size();
  double sum = 0.0;
  for (std::size_t jy = 0; jy < ny; ++jy) {
    const int j = lo_[1] + static_cast<int>(jy);
    for (std::size_t ix = 0; ix < nx; ++ix) {
      const int i = lo_[0] + static_cast<int>(ix);
      // The control volume of the face: centre to centre along d, the cell across.
      const double x0 = d == 0 ? ax.centre(i - 1) : ax.face(i),
                   x1 = d == 0 ? ax.centre(i) : ax.face(i + 1);
      const double y0 = d == 1 ? ay.centre(j - 1) : ay.face(j),
                   y1 = d == 1 ? ay.centre(j) : ay.face(j + 1);
      const double v = overlap(x0, x1, box_[0], box_[2]) * overlap(y0, y1, box_[1], box_[3]);
      if (v > 0.0) sum += v * field_[d][ix + nx * jy];
    }
  }
  return sum;
}

ForceRecord BodyForces::measure(PetscVec u, PetscVec p, PetscVec phi, double t) {
  gather(u, p, phi);
  ForceRecord r;
  r.t = t;
  // Surface integral: the trapezoidal rule in the angle, spectrally accurate for a smooth
  // periodic integrand; about two points per wall spacing.
  const double h = wall_spacing(body_.center[0] + body_.radius, body_.center[1]);
  const int n = std::max(64, 4 * static_cast<int>(std::ceil(pi * body_.radius / h)));
  double fx = 0.0, fy = 0.0;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * pi * k / n;
    const double nx = std::cos(angle), ny = std::sin(angle);
    const Sample U = wall_fit(0, angle), V = wall_fit(1, angle);
    const double pw = wall_fit(2, angle).value;
    // d u_t / dn = t . (grad u) n with t = (n_y, -n_x)
    const double shear = ny * (U.dx * nx + U.dy * ny) - nx * (V.dx * nx + V.dy * ny);
    const double ds = 2.0 * pi * body_.radius / n;
    fx += (nu_ * shear * ny - pw * nx) * ds;
    fy += -(nu_ * shear * nx + pw * ny) * ds;
  }
  r.drag_surface = scale_ * fx;
  r.lift_surface = scale_ * fy;
  r.pressure_difference = rho_ * (wall_pressure(pi) - wall_pressure(0.0));
  // Momentum balance over the box.
  double sx = 0.0, sy = 0.0;
  for (int side = 0; side < 4; ++side) {
    const int along = side < 2 ? 1 : 0;  // sides 0, 1: x = const (left, right)
    const double normal = side % 2 == 0 ? -1.0 : 1.0;
    const double at = side < 2 ? box_[side == 0 ? 0 : 2] : box_[side == 2 ? 1 : 3];
    const double a0 = box_[along], a1 = box_[along + 2];
    const int pieces = static_cast<int>(std::ceil((a1 - a0) / h));
    for (int q = 0; q < pieces; ++q) {
      const double c0 = a0 + (a1 - a0) * q / pieces, c1 = a0 + (a1 - a0) * (q + 1) / pieces;
      for (int g = 0; g < 3; ++g) {
        const double s = 0.5 * (c0 + c1) + 0.5 * (c1 - c0) * gauss_x[g];
        const double w = 0.5 * (c1 - c0) * gauss_w[g];
        const double x = along == 1 ? at : s, y = along == 1 ? s : at;
        const Sample U = interpolate(0, x, y), V = interpolate(1, x, y), P = interpolate(2, x, y);
        const double n_x = along == 1 ? normal : 0.0, n_y = along == 1 ? 0.0 : normal;
        const double un = U.value * n_x + V.value * n_y;
        const double sxx = -P.value + 2.0 * nu_ * U.dx, syy = -P.value + 2.0 * nu_ * V.dy;
        const double sxy = nu_ * (U.dy + V.dx);
        sx += w * (sxx * n_x + sxy * n_y - U.value * un);
        sy += w * (sxy * n_x + syy * n_y - V.value * un);
      }
    }
  }
  const std::array<double, 2> m = {box_momentum(0), box_momentum(1)};
  std::array<double, 2> dm = {0.0, 0.0};
  const std::size_t k = history_t_.size();
  if (k >= 1 && t > history_t_[k - 1]) {
    const double h1 = t - history_t_[k - 1];
    if (k >= 2) {
      const double h0 = history_t_[k - 1] - history_t_[k - 2], w = h1 / h0;
      for (int d = 0; d < 2; ++d) {
        dm[d] = ((1.0 + 2.0 * w) / (1.0 + w) * m[d] - (1.0 + w) * history_m_[k - 1][d] +
                 w * w / (1.0 + w) * history_m_[k - 2][d]) /
                h1;
      }
    } else {
      for (int d = 0; d < 2; ++d) dm[d] = (m[d] - history_m_[k - 1][d]) / h1;
    }
  }
  if (k == 0 || t > history_t_[k - 1]) {
    history_t_.push_back(t);
    history_m_.push_back(m);
    if (history_t_.size() > 2) {
      history_t_.erase(history_t_.begin());
      history_m_.erase(history_m_.begin());
    }
  }
  r.drag = scale_ * (sx - dm[0]);
  r.lift = scale_ * (sy - dm[1]);
  return r;
}

double BodyForces::recirculation_length() const {
  const double x0 = body_.center[0] + body_.radius, y = body_.center[1];
  const double h = wall_spacing(x0, y);
  const double end =
      std::min(nodes_x_[0].back(), body_.center[0] + body_.radius + 6.0 * body_.radius);
  double previous = 0.0, xp = x0;
  bool behind = false;
  for (double x = x0 + 0.25 * h; x < end; x += 0.25 * h) {
    const double u = interpolate(0, x, y).value;
    if (u < 0.0) behind = true;
    if (behind && u >= 0.0) {
      const double xr = xp + (x - xp) * (0.0 - previous) / (u - previous);
      return xr - x0;
    }
    previous = u;
    xp = x;
  }
  return behind ? NAN : 0.0;
}

void BodyForces::save(Checkpoint& c, const std::string& prefix) const {
  std::vector<double> h;
  for (std::size_t k = 0; k < history_t_.size(); ++k) {
    h.insert(h.end(), {history_t_[k], history_m_[k][0], history_m_[k][1]});
  }
  c.write(prefix + "/momentum_history", std::span<const double>(h));
}

void BodyForces::load(const Checkpoint& c, const std::string& prefix) {
  const std::vector<double> h = c.array(prefix + "/momentum_history");
  history_t_.clear();
  history_m_.clear();
  for (std::size_t k = 0; k + 2 < h.size(); k += 3) {
    history_t_.push_back(h[k]);
    history_m_.push_back({h[k + 1], h[k + 2]});
  }
}

}  // namespace parallax::eulerian
