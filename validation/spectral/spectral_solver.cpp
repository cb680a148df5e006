#include "validation/spectral/spectral_solver.h"

#include <fftw3.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "core/analytic/exact_flow.h"
#include "core/analytic/random_vortices.h"
#include "core/analytic/shear_layer.h"
#include "core/analytic/taylor_green.h"
#include "core/checkpoint.h"
#include "core/errors.h"
#include "core/grid.h"
#include "core/output.h"
#include "core/parallel.h"
#include "core/scales.h"

namespace parallax {

namespace {

using cplx = std::complex<double>;
constexpr double two_pi = 2.0 * std::numbers::pi;
// Arrays hold three axes and three components; a 2D box has one cell along z and no w. The
// vorticity of a 2D field is its z component only.
constexpr int max_dim = 3;

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using FftwBuffer = std::unique_ptr<T, FftwFree>;

using Field = std::vector<cplx>;                 // one component's half spectrum
using VectorField = std::array<Field, max_dim>;  // u^ per component (dim_ of them used)

// The initial velocity a scene starts from, at a point.
std::function<Vec(const Vec&)> initial_velocity(const Scene& scene) {
  if (scene.initial_as<TurbulenceState>()) {
    auto field = std::make_shared<RandomVortices>(RandomVortices::from_scene(scene));
    return [field](const Vec& x) { return field->velocity(x); };
  }
  if (const auto* layer = scene.initial_as<ShearLayerState>()) {
    return [s = *layer, d = scene.domain](const Vec& x) { return shear_layer_velocity(s, d, x); };
  }
  if (const auto* tg = scene.initial_as<TaylorGreen3DState>()) {
    return [s = *tg, d = scene.domain](const Vec& x) { return taylor_green_3d_velocity(s, d, x); };
  }
  std::shared_ptr<ExactFlow> flow = make_exact_flow(scene);
  return [flow](const Vec& x) { return flow->velocity(x, 0.0); };
}

class SpectralSolver : public Solver {
 public:
  ~SpectralSolver() override {
    if (forward_) fftw_destroy_plan(forward_);
    if (inverse_) fftw_destroy_plan(inverse_);
  }

  std::string_view name() const override { return "spectral"; }

  Support supports(const Scene& scene) const override {
    const Domain& d = scene.domain;
    for (int a = 0; a < d.dim; ++a) {
      if (!d.periodic(a)) {
        return Support::no(fmt::format(
            "a Fourier basis needs a box periodic in every direction; axis {} is not", "xyz"[a]));
      }
    }
    if (!scene.bodies.empty()) return Support::no("a Fourier basis holds no immersed body");
    if (scene.gravity || scene.body_force) {
      return Support::no("the spectral solver builds no body force (gravity or body_force)");
    }
    if (!scene.initial_as<TurbulenceState>() && !scene.initial_as<TaylorGreenState>() &&
        !scene.initial_as<ShearLayerState>() && !scene.initial_as<TaylorGreen3DState>()) {
      return Support::no(
          fmt::format("the spectral solver starts from turbulence, a shear layer or a Taylor–Green "
                      "vortex (2D or 3D), not from '{}'",
                      initial_name(scene.initial)));
    }
    return Support::yes();
  }

  std::vector<Term> terms(const Scene& scene) const override {
    std::vector<Term> t = {
        {"convection", "pseudo-spectral, rotational form u x w, dealiased by the 2/3 rule"},
        {"pressure", "Leray projection of every mode, P = I - k k^T / |k|^2"},
        {"time", "Lawson's integrating-factor Runge–Kutta 4, dt by the advective CFL"}};
    if (scene.fluid.viscous()) {
      t.push_back({"viscous diffusion",
                   fmt::format("exact integrating factor exp(-nu |k|^2 t), nu = {:g} m^2/s",
                               *scene.fluid.viscosity)});
    }
    if (forcing_.amplitude != 0.0) {
      t.push_back({"forcing", fmt::format("{:g} sin(2 pi {} y / Ly) e_x m/s^2", forcing_.amplitude,
                                          forcing_.mode)});
    }
    return t;
  }

  std::vector<StabilityBound> bounds(const Scene& scene, const Resolution& level) const override {
    const auto n = scene.cells(level);
    double inverse = 0.0;
    for (int a = 0; a < scene.domain.dim; ++a) inverse += n[a] / scene.domain.length(a);
    const double cfl = level.cfl.value_or(scene.time.cfl);
    return {{"advective CFL", cfl / (velocity_scale(scene) * inverse),
             fmt::format("CFL / max sum_a |u_a| / h_a, CFL = {:g}, estimated with U = {:g} m/s "
                         "(viscous term integrated exactly)",
                         cfl, velocity_scale(scene))}};
  }

  void start(const Scene& scene, const Resolution& level) override {
    const Support s = supports(scene);
    if (!s.ok) {
      throw InputError(
          fmt::format("{}: the spectral solver cannot run it: {}", scene.file, s.reason));
    }
    scene_ = &scene;
    cfl_ = level.cfl.value_or(scene.time.cfl);
    nu_ = scene.fluid.viscosity.value_or(0.0);
    const auto cells = scene.cells(level);
    dim_ = scene.domain.dim;
    n_ = {1, 1, 1};
    length_ = {1.0, 1.0, 1.0};
    h_ = {1.0, 1.0, 1.0};
    origin_ = {0.0, 0.0, 0.0};
    for (int a = 0; a < dim_; ++a) {
      n_[a] = cells[a];
      length_[a] = scene.domain.length(a);
      h_[a] = length_[a] / n_[a];
      origin_[a] = scene.domain.lo[a] + 0.5 * h_[a];  // collocation points at cell centres
      if (n_[a] < 8) {
        throw InputError(fmt::format("{}: the spectral solver needs 8 cells or more along {}",
                                     scene.file, "xyz"[a]));
      }
    }
    build_transforms();
    build_wavenumbers();
    // The initial state: the scene's velocity at the collocation points, transformed.
    const auto u0 = initial_velocity(scene);
    for (int k = 0; k < n_[2]; ++k) {
      for (int j = 0; j < n_[1]; ++j) {
        for (int i = 0; i < n_[0]; ++i) {
          const Vec u = u0(point(i, j, k));
          for (int c = 0; c < dim_; ++c) phys_[c][index(i, j, k)] = u[c];
        }
      }
    }
    const double before = physical_energy();
    for (int c = 0; c < dim_; ++c) to_modes(phys_[c], u_[c]);
    project(u_);
    const double after = modal_energy(u_);
    if (std::abs(after - before) > 1e-10 * before) {
      throw InputError(fmt::format(
          "{}: the initial field is not resolved by {} modes: {:.3g} of its energy lies "
          "above the 2/3 dealiasing cut or in divergence (refine the level's cells)",
          scene.file, fmt::join(n_.begin(), n_.begin() + dim_, " x "),
          std::abs(after - before) / before));
    }
    if (forcing_.amplitude != 0.0) build_forcing();
    t_ = 0.0;
    refresh_physical();
  }

  double time() const override { return t_; }

  double stable_dt() const override { return rate_ > 0.0 ? cfl_ / rate_ : scene_->time.end; }

  void advance(double dt) override {
    // Lawson's IF-RK4 in the factor's variables: with E = exp(-nu k^2 dt), E2 = its square root,
    //   u1 = E2 (u + dt/2 N(u)),  u2 = E2 u + dt/2 N(u1),  u3 = E u + dt E2 N(u2),
    //   u_new = E u + dt/6 (E N(u) + 2 E2 (N(u1) + N(u2)) + N(u3)).
    decay(dt);
    nonlinear(u_, n1_, true);
    combine(stage_,
            [&](std::size_t q, int c) { return e2_[q] * (u_[c][q] + 0.5 * dt * n1_[c][q]); });
    nonlinear(stage_, n2_, false);
    combine(stage_, [&](std::size_t q, int c) { return e2_[q] * u_[c][q] + 0.5 * dt * n2_[c][q]; });
    nonlinear(stage_, n3_, false);
    combine(stage_,
            [&](std::size_t q, int c) { return e_[q] * u_[c][q] + dt * e2_[q] * n3_[c][q]; });
    nonlinear(stage_, n4_, false);
    for (int c = 0; c < dim_; ++c) {
      for (std::size_t q = 0; q < modes(); ++q) {
        u_[c][q] =
            e_[q] * u_[c][q] +
            dt / 6.0 * (e_[q] * n1_[c][q] + 2.0 * e2_[q] * (n2_[c][q] + n3_[c][q]) + n4_[c][q]);
      }
    }
    t_ += dt;
    refresh_physical();
    if (!std::isfinite(rate_)) {
      throw SolverUnstable(fmt::format(
          "the spectral solution is no longer finite at t = {:.6g} s (dt = {:.3g} s)", t_, dt));
    }
  }

  Diagnostics diagnostics() const override {
    return {
        scene_->fluid.density * volume() * modal_energy(u_),
        {{"enstrophy", enstrophy()}, {"palinstrophy", palinstrophy()}, {"max_velocity", umax_}}};
  }

  void sample_velocity(std::span<const Vec> points, std::span<Vec> out) const override {
    if (dim_ == 3) return sample_velocity_3d(points, out);
    // Points that share a y share the inner sums g_c(kx) = sum_ky u^_c(kx, ky) e^{i ky y}.
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return points[a][1] < points[b][1]; });
    const int kept_x = n_[0] / 3, kept_y = n_[1] / 3;
    std::vector<int> rows;  // the kept jy
    for (int j = 0; j < n_[1]; ++j) {
      if (std::abs(signed_index(j, n_[1])) <= kept_y) rows.push_back(j);
    }
    std::array<std::vector<cplx>, 2> g;
    for (auto& v : g) v.assign(static_cast<std::size_t>(kept_x) + 1, 0.0);
    for (std::size_t s = 0; s < order.size();) {
      const double y = points[order[s]][1] - origin_[1];
      for (auto& v : g) std::fill(v.begin(), v.end(), cplx(0.0));
      for (int j : rows) {
        const cplx e = std::polar(1.0, two_pi * signed_index(j, n_[1]) * y / length_[1]);
        for (int i = 0; i <= kept_x; ++i) {
          for (int c = 0; c < 2; ++c) g[c][i] += u_[c][mode(i, j, 0)] * e;
        }
      }
      std::size_t r = s;
      while (r < order.size() && points[order[r]][1] == points[order[s]][1]) {
        const double x = points[order[r]][0] - origin_[0];
        Vec u = Vec::Zero();
        for (int i = 0; i <= kept_x; ++i) {
          const cplx e = std::polar(1.0, two_pi * i * x / length_[0]);
          const double w = weight(i);
          for (int c = 0; c < 2; ++c) u[c] += w * (g[c][i] * e).real();
        }
        out[order[r]] = u;
        ++r;
      }
      s = r;
    }
  }

  // The collocation points are the cell centres.
  std::optional<std::array<Vec, 3>> staggering() const override {
    std::array<Vec, 3> at;
    at.fill(Vec::Constant(0.5));
    return at;
  }

  ResolutionInfo resolution() const override {
    ResolutionInfo r;
    for (int a = 0; a < dim_; ++a) r.cells.push_back(n_[a]);
    r.unknowns = static_cast<long>(points());
    r.h = *std::min_element(h_.begin(), h_.begin() + dim_);
    r.unit = "mode";
    return r;
  }

  Metrics metrics() const override {
    Metrics m = {{"kinetic_energy", scene_->fluid.density * volume() * modal_energy(u_)},
                 {"enstrophy", enstrophy()},
                 {"palinstrophy", palinstrophy()},
                 {"max_velocity", umax_}};
    if (auto flow = scene_->initial_as<TaylorGreenState>() ? make_exact_flow(*scene_) : nullptr) {
      double err = 0.0, norm = 0.0;
      for (int j = 0; j < n_[1]; ++j) {
        for (int i = 0; i < n_[0]; ++i) {
          const Vec ue = flow->velocity(point(i, j, 0), t_);
          for (int c = 0; c < dim_; ++c) {
            err += std::pow(phys_[c][index(i, j, 0)] - ue[c], 2);
            norm += ue[c] * ue[c];
          }
        }
      }
      m["velocity_error_l2_native"] = std::sqrt(err / norm);
    }
    return m;
  }

  void write(Output& out) const override {
    const std::array<long, 3> n{n_[0], n_[1], n_[2]};
    std::vector<double> velocity, vorticity;
    const int vorticity_components = dim_ == 3 ? 3 : 1;
    if (is_root()) {
      std::array<std::vector<double>, 3> wp;
      for (int c = 3 - vorticity_components; c < 3; ++c) {
        Field w(modes());
        vorticity_modes(u_, c, w);
        wp[c].assign(points(), 0.0);
        to_points(w, wp[c]);
      }
      for (std::size_t p = 0; p < points(); ++p) {
        velocity.insert(velocity.end(), {phys_[0][p], phys_[1][p], dim_ == 3 ? phys_[2][p] : 0.0});
        for (int c = 3 - vorticity_components; c < 3; ++c) vorticity.push_back(wp[c][p]);
      }
    }
    Block b = Block::whole(n);
    if (!is_root()) b.count = {0, 0, 0};
    const CartesianGrid grid =
        CartesianGrid::uniform(dim_, scene_->domain.lo, scene_->domain.hi, {n_[0], n_[1], n_[2]});
    const FieldView fields[] = {{"velocity", Centering::cell, 3, velocity},
                                {"vorticity", Centering::cell, vorticity_components, vorticity}};
    out.cartesian("spectral", grid, b, fields);
  }

  void save(Checkpoint& c) const override {
    c.write("spectral/time", t_);
    for (int a = 0; a < dim_; ++a) {
      const auto* raw = reinterpret_cast<const double*>(u_[a].data());
      c.write(fmt::format("spectral/u_hat_{}", a), std::span<const double>(raw, 2 * modes()));
    }
  }

  void load(const Checkpoint& c) override {
    t_ = c.number("spectral/time");
    for (int a = 0; a < dim_; ++a) {
      const auto v = c.array(fmt::format("spectral/u_hat_{}", a));
      if (v.size() != 2 * modes()) {
        throw InputError(fmt::format("the checkpoint holds {} modes of u_{}; this level has {}",
                                     v.size() / 2, a, modes()));
      }
      std::copy(v.begin(), v.end(), reinterpret_cast<double*>(u_[a].data()));
    }
    refresh_physical();
  }

  void set_forcing(const spectral::Forcing& f) { forcing_ = f; }

 private:
  // Sizes and indices: points [z][y][x] with x fastest, modes [z][y][x / 2 + 1].
  std::size_t points() const { return static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]; }
  std::size_t modes() const { return static_cast<std::size_t>(nxc()) * n_[1] * n_[2]; }
  int nxc() const { return n_[0] / 2 + 1; }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  std::size_t mode(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * nxc() + i;
  }
  static int signed_index(int j, int n) { return j <= n / 2 ? j : j - n; }
  // A half-spectrum column's multiplicity: its conjugate twin is not stored (kx = 0 and the
  // Nyquist column of an even N are their own twins).
  double weight(int i) const { return i == 0 || (n_[0] % 2 == 0 && i == n_[0] / 2) ? 1.0 : 2.0; }
  Vec point(int i, int j, int k) const {
    return Vec(origin_[0] + i * h_[0], origin_[1] + j * h_[1],
               dim_ == 3 ? origin_[2] + k * h_[2] : 0.0);
  }
  double volume() const { return length_[0] * length_[1] * length_[2]; }

  // The Fourier series at each point: sum over the kept modes of u^ e^{i k.x}, the x, y and z
  // factors tabulated per point (3D; cost points x kept modes).
  void sample_velocity_3d(std::span<const Vec> points, std::span<Vec> out) const {
    const int kept[3] = {n_[0] / 3, n_[1] / 3, n_[2] / 3};
    std::array<std::vector<int>, 3> rows;  // the kept indices along y and z
    for (int a = 1; a < 3; ++a) {
      for (int j = 0; j < n_[a]; ++j) {
        if (std::abs(signed_index(j, n_[a])) <= kept[a]) rows[a].push_back(j);
      }
    }
    std::vector<cplx> ex(kept[0] + 1), ey(n_[1]), ez(n_[2]);
    for (std::size_t p = 0; p < points.size(); ++p) {
      const Vec x = points[p];
      // At a collocation point the series is the point value the transforms hold.
      std::array<int, 3> node{};
      bool on_node = true;
      for (int a = 0; a < 3 && on_node; ++a) {
        const double f = (x[a] - origin_[a]) / h_[a];
        node[a] = static_cast<int>(std::lround(f));
        on_node = std::abs(f - node[a]) < 1e-9 && node[a] >= 0 && node[a] < n_[a];
      }
      if (on_node) {
        const std::size_t q = index(node[0], node[1], node[2]);
        out[p] = Vec(phys_[0][q], phys_[1][q], phys_[2][q]);
        continue;
      }
      for (int i = 0; i <= kept[0]; ++i) {
        ex[i] = std::polar(weight(i), two_pi * i * (x[0] - origin_[0]) / length_[0]);
      }
      for (int j : rows[1]) {
        ey[j] = std::polar(1.0, two_pi * signed_index(j, n_[1]) * (x[1] - origin_[1]) / length_[1]);
      }
      for (int k : rows[2]) {
        ez[k] = std::polar(1.0, two_pi * signed_index(k, n_[2]) * (x[2] - origin_[2]) / length_[2]);
      }
      Vec u = Vec::Zero();
      for (int k : rows[2]) {
        for (int j : rows[1]) {
          const cplx eyz = ey[j] * ez[k];
          const std::size_t row = mode(0, j, k);
          for (int i = 0; i <= kept[0]; ++i) {
            const cplx e = ex[i] * eyz;
            for (int c = 0; c < 3; ++c) u[c] += (u_[c][row + i] * e).real();
          }
        }
      }
      out[p] = u;
    }
  }

  void build_transforms() {
    real_.reset(static_cast<double*>(fftw_malloc(sizeof(double) * points())));
    spec_.reset(static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * modes())));
    // FFTW's arrays are [slow][fast] = [z][y][x]. FFTW_ESTIMATE, not FFTW_MEASURE: a measured plan
    // depends on the timings of the moment (1 run in 16 on a loaded machine chose another), and
    // another plan rounds differently, so a restarted run (or a second run) would not reproduce
    // an uninterrupted one bitwise.
    const int rank = dim_;
    const int sizes[3] = {dim_ == 3 ? n_[2] : n_[1], dim_ == 3 ? n_[1] : n_[0], n_[0]};
    forward_ = fftw_plan_dft_r2c(rank, sizes, real_.get(), spec_.get(), FFTW_ESTIMATE);
    inverse_ = fftw_plan_dft_c2r(rank, sizes, spec_.get(), real_.get(), FFTW_ESTIMATE);
    for (int c = 0; c < max_dim; ++c) {
      const std::size_t m = c < dim_ ? modes() : 0, p = c < dim_ ? points() : 0;
      u_[c].assign(m, 0.0);
      stage_[c].assign(m, 0.0);
      for (VectorField* f : {&n1_, &n2_, &n3_, &n4_}) (*f)[c].assign(m, 0.0);
      phys_[c].assign(p, 0.0);
      phys_stage_[c].assign(p, 0.0);
      product_[c].assign(p, 0.0);
      // The vorticity: the z component in 2D, all three in 3D.
      const bool w = dim_ == 3 || c == 2;
      w_phys_[c].assign(w ? points() : 0, 0.0);
      w_modes_[c].assign(w ? modes() : 0, 0.0);
    }
  }

  void build_wavenumbers() {
    k_.assign(modes(), {0.0, 0.0, 0.0});
    k2_.assign(modes(), 0.0);
    keep_.assign(modes(), 0.0);
    for (int k = 0; k < n_[2]; ++k) {
      const int sk = signed_index(k, n_[2]);
      for (int j = 0; j < n_[1]; ++j) {
        const int sj = signed_index(j, n_[1]);
        for (int i = 0; i < nxc(); ++i) {
          const std::size_t q = mode(i, j, k);
          k_[q] = {two_pi * i / length_[0], two_pi * sj / length_[1],
                   dim_ == 3 ? two_pi * sk / length_[2] : 0.0};
          k2_[q] = k_[q][0] * k_[q][0] + k_[q][1] * k_[q][1] + k_[q][2] * k_[q][2];
          // The 2/3 rule: |m_a| <= N_a / 3 along every axis survives.
          keep_[q] = (3 * i <= n_[0] && 3 * std::abs(sj) <= n_[1] &&
                      (dim_ < 3 || 3 * std::abs(sk) <= n_[2]))
                         ? 1.0
                         : 0.0;
        }
      }
    }
    e_.assign(modes(), 1.0);
    e2_.assign(modes(), 1.0);
  }

  void build_forcing() {
    for (int c = 0; c < dim_; ++c) forcing_modes_[c].assign(modes(), 0.0);
    std::vector<double> f(points());
    for (int k = 0; k < n_[2]; ++k) {
      for (int j = 0; j < n_[1]; ++j) {
        for (int i = 0; i < n_[0]; ++i) {
          const double y = point(i, j, k)[1] - scene_->domain.lo[1];
          f[index(i, j, k)] =
              forcing_.amplitude * std::sin(two_pi * forcing_.mode * y / length_[1]);
        }
      }
    }
    to_modes(f, forcing_modes_[0]);
  }

  void decay(double dt) {
    if (dt == last_dt_) return;
    for (std::size_t q = 0; q < modes(); ++q) {
      e_[q] = std::exp(-nu_ * k2_[q] * dt);
      e2_[q] = std::exp(-0.5 * nu_ * k2_[q] * dt);
    }
    last_dt_ = dt;
  }

  // u^ = FFT(u) / N.
  void to_modes(const std::vector<double>& in, Field& out) const {
    std::copy(in.begin(), in.end(), real_.get());
    fftw_execute(forward_);
    const double scale = 1.0 / static_cast<double>(points());
    const auto* s = reinterpret_cast<const cplx*>(spec_.get());
    for (std::size_t q = 0; q < modes(); ++q) out[q] = s[q] * scale;
  }
  // u = IFFT(u^) (c2r destroys its input: it works on a copy).
  void to_points(const Field& in, std::vector<double>& out) const {
    std::copy(in.begin(), in.end(), reinterpret_cast<cplx*>(spec_.get()));
    fftw_execute(inverse_);
    std::copy(real_.get(), real_.get() + points(), out.begin());
  }

  // Component c of w^ = i k x u^ (u^ has no z component in 2D).
  cplx vorticity_mode(const VectorField& u, std::size_t q, int c) const {
    const int a = (c + 1) % 3, b = (c + 2) % 3;
    const cplx ub = b < dim_ ? u[b][q] : cplx(0.0), ua = a < dim_ ? u[a][q] : cplx(0.0);
    return cplx(0.0, 1.0) * (k_[q][a] * ub - k_[q][b] * ua);
  }
  void vorticity_modes(const VectorField& u, int c, Field& w) const {
    for (std::size_t q = 0; q < modes(); ++q) w[q] = vorticity_mode(u, q, c);
  }

  // Dealias and project onto divergence-free fields.
  void project(VectorField& f) const {
    for (std::size_t q = 0; q < modes(); ++q) {
      if (keep_[q] == 0.0 || k2_[q] == 0.0) {
        for (int c = 0; c < dim_; ++c) f[c][q] = 0.0;
        continue;
      }
      cplx kf = 0.0;
      for (int c = 0; c < dim_; ++c) kf += k_[q][c] * f[c][q];
      for (int c = 0; c < dim_; ++c) f[c][q] -= k_[q][c] * kf / k2_[q];
    }
  }

  // N(u^) = P[F(u x w)]_(2/3) + f^. At the step's first stage u^ is the current state, whose
  // physical velocity refresh_physical() already holds.
  void nonlinear(const VectorField& u, VectorField& out, bool current) {
    if (!current) {
      for (int c = 0; c < dim_; ++c) to_points(u[c], phys_stage_[c]);
    }
    const auto& phys = current ? phys_ : phys_stage_;
    if (dim_ == 2) {
      vorticity_modes(u, 2, w_modes_[2]);
      to_points(w_modes_[2], w_phys_[2]);
      const auto& w = w_phys_[2];
      for (std::size_t p = 0; p < points(); ++p) {
        // (u, v, 0) x (0, 0, w) = (v w, -u w, 0)
        product_[0][p] = phys[1][p] * w[p];
        product_[1][p] = -phys[0][p] * w[p];
      }
    } else {
      for (int c = 0; c < 3; ++c) {
        vorticity_modes(u, c, w_modes_[c]);
        to_points(w_modes_[c], w_phys_[c]);
      }
      const auto &w0 = w_phys_[0], &w1 = w_phys_[1], &w2 = w_phys_[2];
      for (std::size_t p = 0; p < points(); ++p) {
        product_[0][p] = phys[1][p] * w2[p] - phys[2][p] * w1[p];
        product_[1][p] = phys[2][p] * w0[p] - phys[0][p] * w2[p];
        product_[2][p] = phys[0][p] * w1[p] - phys[1][p] * w0[p];
      }
    }
    for (int c = 0; c < dim_; ++c) to_modes(product_[c], out[c]);
    project(out);
    if (forcing_.amplitude != 0.0) {
      for (int c = 0; c < dim_; ++c) {
        for (std::size_t q = 0; q < modes(); ++q) out[c][q] += forcing_modes_[c][q];
      }
    }
  }

  template <class F>
  void combine(VectorField& out, F&& f) const {
    for (int c = 0; c < dim_; ++c) {
      for (std::size_t q = 0; q < modes(); ++q) out[c][q] = f(q, c);
    }
  }

  // The physical velocity of the current state, its largest |u| and CFL rate.
  void refresh_physical() {
    for (int c = 0; c < dim_; ++c) to_points(u_[c], phys_[c]);
    double rate = 0.0, umax2 = 0.0;
    for (std::size_t p = 0; p < points(); ++p) {
      double r = 0.0, u2 = 0.0;
      for (int c = 0; c < dim_; ++c) {
        r += std::abs(phys_[c][p]) / h_[c];
        u2 += phys_[c][p] * phys_[c][p];
      }
      if (!(r <= rate)) rate = std::isnan(r) ? r : std::max(rate, r);
      if (std::isnan(rate)) break;
      umax2 = std::max(umax2, u2);
    }
    rate_ = rate, umax_ = std::sqrt(umax2);
  }

  // <|u|^2> / 2 from the modes (Parseval) and from the points.
  double modal_energy(const VectorField& u) const {
    double e = 0.0;
    for (std::size_t q = 0; q < modes(); ++q) {
      const int i = static_cast<int>(q % nxc());
      for (int c = 0; c < dim_; ++c) e += weight(i) * std::norm(u[c][q]);
    }
    return 0.5 * e;
  }
  double physical_energy() const {
    double e = 0.0;
    for (int c = 0; c < dim_; ++c) {
      for (double v : phys_[c]) e += v * v;
    }
    return 0.5 * e / static_cast<double>(points());
  }
  // <|w|^2> / 2 and <|grad w|^2> / 2.
  double enstrophy() const { return vorticity_moment(0); }
  double palinstrophy() const { return vorticity_moment(1); }
  double vorticity_moment(int power) const {
    double z = 0.0;
    for (std::size_t q = 0; q < modes(); ++q) {
      const int i = static_cast<int>(q % nxc());
      double w2 = 0.0;
      for (int c = dim_ == 3 ? 0 : 2; c < 3; ++c) w2 += std::norm(vorticity_mode(u_, q, c));
      z += weight(i) * w2 * (power ? k2_[q] : 1.0);
    }
    return 0.5 * z;
  }

  const Scene* scene_ = nullptr;
  int dim_ = 2;
  std::array<int, max_dim> n_{1, 1, 1};
  std::array<double, max_dim> length_{}, h_{}, origin_{};
  double cfl_ = 0.5, nu_ = 0.0, t_ = 0.0, last_dt_ = NAN, rate_ = 0.0, umax_ = 0.0;
  spectral::Forcing forcing_;
  FftwBuffer<double> real_;
  FftwBuffer<fftw_complex> spec_;
  fftw_plan forward_ = nullptr, inverse_ = nullptr;
  std::vector<std::array<double, max_dim>> k_;
  std::vector<double> k2_, keep_, e_, e2_;
  VectorField u_, stage_, n1_, n2_, n3_, n4_, forcing_modes_;
  std::array<std::vector<double>, max_dim> phys_, phys_stage_, product_, w_phys_;
  VectorField w_modes_;
};

}  // namespace

std::unique_ptr<Solver> make_spectral_solver() {
  return std::make_unique<SpectralSolver>();
}

namespace spectral {

void set_forcing(Solver& solver, const Forcing& f) {
  auto* s = dynamic_cast<SpectralSolver*>(&solver);
  if (!s) throw InputError(fmt::format("{} is not the spectral solver", solver.name()));
  s->set_forcing(f);
}

}  // namespace spectral

}  // namespace parallax
