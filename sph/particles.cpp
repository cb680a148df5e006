#include "sph/particles.h"
#include "sph/system_limits.h"

#include <algorithm>

namespace parallax::sph {

namespace {

void permute_column(Column& c, const std::vector<int>& order, Column& scratch) {
  if (c.empty()) return;
  scratch.resize(order.size());
  const long n = static_cast<long>(order.size());
#pragma omp parallel for schedule(static) if (n >= parallel_from)
  for (long i = 0; i < n; ++i) scratch[i] = c[order[i]];
  c.swap(scratch);
}

void remove_from(Column& c, const std::vector<char>& drop) {
  if (c.empty()) return;
  std::size_t k = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (!drop[i]) c[k++] = c[i];
  }
  c.resize(k);
}

void resize_axes(Axes& a, long n) {
  for (auto& c : a) c.assign(n, 0.0);
}

// Work arrays keep their entries (each sweep recomputes them); new ones are zero.
void grow_axes(Axes& a, long n) {
  for (auto& c : a) c.resize(n, 0.0);
}

}  // namespace

void FluidParticles::resize(long n) {
  for (auto& [name, c] : state_columns()) c->assign(n, 0.0);
  resize_work();
}

void FluidParticles::resize_work() {
  const long n = size();
  grow_axes(grad_c, n);
  if (measure_body) grow_axes(body_force, n);
  for (Column* c : {&p, &p_over_rho2, &inv_rho, &volume, &rho_dynamic, &div_r}) {
    c->resize(n, 0.0);
  }
}

std::vector<std::pair<std::string, Column*>> FluidParticles::state_columns() {
  std::vector<std::pair<std::string, Column*>> out;
  const char* axis = "xyz";
  for (int a = 0; a < 3; ++a) {
    out.push_back({std::string("x") + axis[a], &x[a]});
    out.push_back({std::string("u") + axis[a], &u[a]});
    out.push_back({std::string("force_") + axis[a], &force[a]});
    out.push_back({std::string("x_build_") + axis[a], &x_build[a]});
    out.push_back({std::string("u_sweep_") + axis[a], &u_sweep[a]});
  }
  out.push_back({"rho", &rho});
  out.push_back({"mass", &mass});
  out.push_back({"drho", &drho});
  out.push_back({"id", &id});
  for (auto& [name, c] : extra) out.push_back({"extra_" + name, &c});
  return out;
}

void FluidParticles::permute(const std::vector<int>& order) {
  Column scratch;
  for (auto& [name, c] : state_columns()) permute_column(*c, order, scratch);
}

void FluidParticles::remove(const std::vector<char>& drop) {
  for (auto& [name, c] : state_columns()) remove_from(*c, drop);
  resize_work();
}

void WallParticles::resize(long n) {
  for (Axes* a : {&x, &u_wall, &u_viscous, &accel}) resize_axes(*a, n);
  for (Column* c : {&viscous_weight, &on_body, &p, &rho, &p_over_rho2, &inv_rho, &mass, &volume})
    c->assign(n, 0.0);
}

void WallParticles::permute(const std::vector<int>& order) {
  Column scratch;
  for (Axes* a : {&x, &u_wall, &u_viscous, &accel}) {
    for (auto& c : *a) permute_column(c, order, scratch);
  }
  for (Column* c : {&viscous_weight, &on_body, &p, &rho, &p_over_rho2, &inv_rho, &mass, &volume}) {
    permute_column(*c, order, scratch);
  }
  std::vector<int> where(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) where[order[i]] = static_cast<int>(i);
  for (int& e : exact) e = where[e];
  std::sort(exact.begin(), exact.end());
}

}  // namespace parallax::sph
