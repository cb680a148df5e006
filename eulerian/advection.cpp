#include "eulerian/advection.h"

#include <cmath>
#include <span>

namespace parallax::eulerian {

Advection::Advection(const Layout& layout)
    : layout_(layout),
      metrics_(layout),
      previous_(layout.owned_faces().size() * layout.dim(), 0.0),
      current_(previous_.size(), 0.0) {}

namespace {

// N_d on the momentum faces of component d; Dim fixed so that the axis loops unroll.
template <int Dim>
void convection(const Layout& layout, const StaggeredMetrics& metrics, int d, const double* u,
                const double* w, double* out) {
  const Strides at(layout.ghost_faces()), owned(layout.owned_faces());
  const double* left = metrics.at(d, d).left();
  const double* right = metrics.at(d, d).right();
  const double* inv_len[3];
  for (int a = 0; a < 3; ++a) inv_len[a] = metrics.at(d, a).inverse_length();
  long s[3];
  for (int a = 0; a < 3; ++a) s[a] = at.step[a] * Dim;
  for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long f = at.at(i, j, k) * Dim;
    const double ud = u[f + d];
    const double up = 0.5 * (ud + u[f + s[d] + d]), down = 0.5 * (u[f - s[d] + d] + ud);
    const double wup = 0.5 * (w[f + d] + w[f + s[d] + d]),
                 wdown = 0.5 * (w[f - s[d] + d] + w[f + d]);
    double n = (wup * up - wdown * down) * inv_len[d][idx[d]];
    const double wl = left[idx[d]], wr = right[idx[d]];
    for (int a = 0; a < Dim; ++a) {
      if (a == d) continue;
      const double fu = wl * w[f - s[d] + s[a] + a] + wr * w[f + s[a] + a];
      const double fl = wl * w[f - s[d] + a] + wr * w[f + a];
      n += (fu * 0.5 * (ud + u[f + s[a] + d]) - fl * 0.5 * (ud + u[f - s[a] + d])) *
           inv_len[a][idx[a]];
    }
    out[owned.at(i, j, k) * Dim + d] = n;
  });
}

}  // namespace

void Advection::evaluate(const double* u, const double* w, std::vector<double>& out) const {
  for (int d = 0; d < layout_.dim(); ++d) {
    if (layout_.dim() == 2) {
      convection<2>(layout_, metrics_, d, u, w, out.data());
    } else {
      convection<3>(layout_, metrics_, d, u, w, out.data());
    }
  }
}

void Advection::add_explicit(const double* u, double dt, double* out, const double* w) {
  evaluate(u, w ? w : u, current_);
  const double r = previous_dt_ > 0.0 ? dt / previous_dt_ : 0.0;
  const double now = 1.0 + 0.5 * r, before = 0.5 * r;
  for (std::size_t n = 0; n < current_.size(); ++n) {
    out[n] -= dt * (now * current_[n] - before * previous_[n]);
  }
  std::swap(previous_, current_);
  previous_dt_ = dt;
}

void Advection::save(Checkpoint& c) const {
  c.write("eulerian/advection_previous", std::span<const double>(previous_), layout_.face_block(),
          layout_.dim());
  c.write("eulerian/advection_previous_dt", previous_dt_);
}

void Advection::load(const Checkpoint& c) {
  c.read("eulerian/advection_previous", std::span<double>(previous_), layout_.face_block(),
         layout_.dim());
  previous_dt_ = c.number("eulerian/advection_previous_dt");
}

std::string Advection::describe() const {
  return "div(u u), symmetry-preserving MAC fluxes, Adams–Bashforth 2";
}

}  // namespace parallax::eulerian
