#include "eulerian/viscous.h"

#include <fmt/format.h>

#include "core/errors.h"
#include "core/parallel.h"

namespace parallax::eulerian {

namespace {

enum class Neighbour { inside, given_face, free_face, ghost_dirichlet, ghost_neumann };

// The neighbours of momentum face (d, idx) in the viscous stencil: f(kind, coefficient A/h, a,
// dir).
template <class F>
void stencil(const Layout& layout, const BoundaryConditions& bc, int d, const int idx[3], F&& f) {
  const Axis& ad = layout.axis(d);
  for (int a = 0; a < layout.dim(); ++a) {
    const Axis& ax = layout.axis(a);
    double across = 1.0;
    for (int b = 0; b < layout.dim(); ++b) {
      if (b != a && b != d) across *= layout.axis(b).width(idx[b]);
    }
    for (int dir = -1; dir <= 1; dir += 2) {
      const int g = idx[a] + dir;
      const Side side = static_cast<Side>(2 * a + (dir > 0 ? 1 : 0));
      if (a == d) {
        const double h = ad.width(dir > 0 ? idx[d] : idx[d] - 1);
        const double coef = across / h;
        Neighbour kind = Neighbour::inside;
        if (ax.bounded() && (g == 0 || g == ax.n())) {
          kind = bc.normal_given(side) ? Neighbour::given_face : Neighbour::free_face;
        }
        f(kind, coef, a, dir);
        continue;
      }
      const double h = ax.spacing(dir > 0 ? idx[a] + 1 : idx[a]);
      const double coef = ad.spacing(idx[d]) * across / h;
      Neighbour kind = Neighbour::inside;
      if (ax.bounded() && (g == -1 || g == ax.n())) {
        kind = bc.tangential(side) == Tangential::dirichlet ? Neighbour::ghost_dirichlet
                                                            : Neighbour::ghost_neumann;
      }
      f(kind, coef, a, dir);
    }
  }
}

}  // namespace

Viscous::Viscous(const Layout& layout, const BoundaryConditions& bc, double nu, double rtol,
                 const ImmersedBoundary* immersed)
    : layout_(layout), bc_(bc), immersed_(immersed), metrics_(layout), nu_(nu), rtol_(rtol) {
  DM dm = layout.face_dm();
  PX_PETSC(DMCreateGlobalVector(dm, volume_.out()));
  rhs_ = duplicate(volume_);
  delta_ = duplicate(volume_);
  guess_.emplace(delta_, "eulerian/viscous_guess");
  {
    WriteArray v(volume_);
    const Strides owned(layout.owned_faces());
    const int dim = layout.dim();
    for_each(layout.owned_faces(), [&](int i, int j, int k) {
      for (int d = 0; d < dim; ++d) v[owned.at(i, j, k) * dim + d] = layout.face_volume(d, i, j, k);
    });
  }
  PX_PETSC(KSPCreate(PetscObjectComm(reinterpret_cast<PetscObject>(dm)), ksp_.out()));
  PX_PETSC(KSPSetOptionsPrefix(ksp_, "viscous_"));
  PX_PETSC(KSPSetType(ksp_, KSPCG));
  PX_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
  PC pc;
  PX_PETSC(KSPGetPC(ksp_, &pc));
  PX_PETSC(PCSetType(pc, PCJACOBI));
  PX_PETSC(KSPSetTolerances(ksp_, rtol_, 0.0, PETSC_DEFAULT, 1000));
  PX_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  PX_PETSC(KSPSetFromOptions(ksp_));
  stiffness_diagonal_ = duplicate(volume_);
  diagonal_ = duplicate(volume_);
  PX_PETSC(DMCreateLocalVector(dm, work_local_.out()));
  PX_PETSC(VecZeroEntries(work_local_));
  stiffness_diagonal();
  const Strides at(layout.owned_faces());
  for (int d = 0; d < layout.dim(); ++d) {
    const IndexBox m = layout.momentum_faces(d);
    for_each(layout.owned_faces(), [&](int i, int j, int k) {
      const bool inside =
          i >= m.lo[0] && i < m.hi[0] && j >= m.lo[1] && j < m.hi[1] && k >= m.lo[2] && k < m.hi[2];
      if (!inside) passive_.push_back(at.at(i, j, k) * layout.dim() + d);
    });
  }
  if (immersed_) {
    const auto& solid = immersed_->solid_entries();
    passive_.insert(passive_.end(), solid.begin(), solid.end());
  }
  PetscInt n = 0;
  PX_PETSC(VecGetLocalSize(volume_, &n));
  PX_PETSC(MatCreateShell(world(), n, n, PETSC_DETERMINE, PETSC_DETERMINE, this, matrix_.out()));
  PX_PETSC(MatShellSetOperation(matrix_, MATOP_MULT,
                                reinterpret_cast<void (*)(void)>(&Viscous::multiply)));
  PX_PETSC(MatShellSetOperation(matrix_, MATOP_GET_DIAGONAL,
                                reinterpret_cast<void (*)(void)>(&Viscous::diagonal)));
  PX_PETSC(MatSetOption(matrix_, MAT_SPD, PETSC_TRUE));
}

namespace {

// out += scale w L u, or with `assign` out = w (u + scale L u), on the momentum faces of d.
void laplacian_2d(const Layout& layout, const StaggeredMetrics& metrics, int d, const double* u,
                  double scale, const double* weight, double* out, bool assign) {
  const Strides at(layout.ghost_faces()), owned(layout.owned_faces());
  const double *upx = metrics.at(d, 0).up(), *downx = metrics.at(d, 0).down();
  const double *upy = metrics.at(d, 1).up(), *downy = metrics.at(d, 1).down();
  const long sy = at.step[1] * 2;
  const IndexBox box = layout.momentum_faces(d);
  for (int j = box.lo[1]; j < box.hi[1]; ++j) {
    const long uo = at.at(0, j, 0) * 2 + d, oo = owned.at(0, j, 0) * 2 + d;
    const double uj = upy[j], dj = downy[j];
    for (int i = box.lo[0]; i < box.hi[0]; ++i) {
      const long f = uo + 2 * i;
      const double c = u[f];
      const double l = (u[f + 2] - c) * upx[i] - (c - u[f - 2]) * downx[i] + (u[f + sy] - c) * uj -
                       (c - u[f - sy]) * dj;
      const long o = oo + 2 * i;
      const double w = weight ? weight[o] : 1.0;
      out[o] = assign ? w * (c + scale * l) : out[o] + scale * l * w;
    }
  }
}

template <int Dim>
void laplacian(const Layout& layout, const StaggeredMetrics& metrics, int d, const double* u,
               double scale, const double* weight, double* out, bool assign) {
  if constexpr (Dim == 2) return laplacian_2d(layout, metrics, d, u, scale, weight, out, assign);
  const Strides at(layout.ghost_faces()), owned(layout.owned_faces());
  const double *up[3], *down[3];
  long s[3];
  for (int a = 0; a < 3; ++a) {
    up[a] = metrics.at(d, a).up();
    down[a] = metrics.at(d, a).down();
    s[a] = at.step[a] * Dim;
  }
  for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long f = at.at(i, j, k) * Dim + d;
    const double c = u[f];
    double l = 0.0;
    for (int a = 0; a < Dim; ++a) {
      l += (u[f + s[a]] - c) * up[a][idx[a]] - (c - u[f - s[a]]) * down[a][idx[a]];
    }
    const long o = owned.at(i, j, k) * Dim + d;
    const double w = weight ? weight[o] : 1.0;
    out[o] = assign ? w * (c + scale * l) : out[o] + scale * l * w;
  });
}

}  // namespace

void Viscous::add_laplacian(const double* u, double scale, double* out) const {
  apply_laplacian(u, scale * nu_, nullptr, out, false);
  if (immersed_) immersed_->correct_laplacian(u, scale * nu_, nullptr, out);
}

void Viscous::apply_laplacian(const double* u, double scale, const double* weight, double* out,
                              bool assign) const {
  for (int d = 0; d < layout_.dim(); ++d) {
    if (layout_.dim() == 2) {
      laplacian<2>(layout_, metrics_, d, u, scale, weight, out, assign);
    } else {
      laplacian<3>(layout_, metrics_, d, u, scale, weight, out, assign);
    }
  }
}

// diag(K), K = -nu V L0: the Jacobi preconditioner's part that does not depend on the step.
void Viscous::stiffness_diagonal() {
  const int dim = layout_.dim();
  WriteArray k(stiffness_diagonal_);
  const Strides at(layout_.owned_faces());
  for (int d = 0; d < dim; ++d) {
    for_each(layout_.momentum_faces(d), [&](int i, int j, int kk) {
      const int idx[3] = {i, j, kk};
      double diagonal = 0.0;
      stencil(layout_, bc_, d, idx, [&](Neighbour kind, double coef, int, int) {
        if (kind == Neighbour::inside || kind == Neighbour::given_face) diagonal += nu_ * coef;
        if (kind == Neighbour::ghost_dirichlet) diagonal += 2.0 * nu_ * coef;
      });
      k[at.at(i, j, kk) * dim + d] = diagonal;
    });
  }
  if (immersed_) immersed_->add_stiffness_diagonal(nu_, k.data());
}

// y = (V + a K) x = V x - a nu V L0 x, matrix-free: x with homogeneous boundary ghosts.
PetscErrorCode Viscous::multiply(Mat m, PetscVec x, PetscVec y) {
  Viscous* self = nullptr;
  PetscCall(MatShellGetContext(m, &self));
  const Layout& layout = self->layout_;
  PetscCall(DMGlobalToLocal(layout.face_dm(), x, INSERT_VALUES, self->work_local_));
  double *w = nullptr, *out = nullptr;
  const double *v = nullptr, *xa = nullptr;
  PetscCall(VecGetArray(self->work_local_, &w));
  self->bc_.fill_homogeneous(w);
  PetscCall(VecGetArray(y, &out));
  PetscCall(VecGetArrayRead(self->volume_, &v));
  PetscCall(VecGetArrayRead(x, &xa));
  self->apply_laplacian(w, -self->a_ * self->nu_, v, out, true);
  if (self->immersed_) self->immersed_->correct_laplacian(w, -self->a_ * self->nu_, v, out);
  for (long p : self->passive_) out[p] = v[p] * xa[p];  // rows outside the momentum equation
  PetscCall(VecRestoreArrayRead(x, &xa));
  PetscCall(VecRestoreArrayRead(self->volume_, &v));
  PetscCall(VecRestoreArray(y, &out));
  PetscCall(VecRestoreArray(self->work_local_, &w));
  return 0;
}

PetscErrorCode Viscous::diagonal(Mat m, PetscVec d) {
  Viscous* self = nullptr;
  PetscCall(MatShellGetContext(m, &self));
  PetscCall(VecCopy(self->diagonal_, d));
  return 0;
}

// H = V + a K for the current a = dt / 2; the preconditioner is refreshed when the step changes.
void Viscous::assemble(double a) {
  a_ = a;
  PX_PETSC(VecWAXPY(diagonal_, a, stiffness_diagonal_, volume_));
  PX_PETSC(MatAssemblyBegin(matrix_, MAT_FINAL_ASSEMBLY));  // a new state: Jacobi is rebuilt
  PX_PETSC(MatAssemblyEnd(matrix_, MAT_FINAL_ASSEMBLY));
  PX_PETSC(KSPSetOperators(ksp_, matrix_, matrix_));
}

int Viscous::solve(PetscVec rhs, double dt) {
  const double a = 0.5 * dt;
  if (a != a_) assemble(a);
  PX_PETSC(VecPointwiseMult(rhs_, rhs, volume_));
  guess_->predict(delta_, dt);
  PX_PETSC(KSPSolve(ksp_, rhs_, delta_));
  KSPConvergedReason reason;
  PX_PETSC(KSPGetConvergedReason(ksp_, &reason));
  PetscInt its = 0;
  PX_PETSC(KSPGetIterationNumber(ksp_, &its));
  if (reason < 0) {
    throw SolverFailure(
        fmt::format("the Crank–Nicolson viscous solve did not converge: {} after "
                    "{} iterations",
                    reason_name(reason), its));
  }
  PX_PETSC(VecCopy(delta_, rhs));
  return static_cast<int>(its);
}

void Viscous::save(Checkpoint& c) const {
  ReadArray d(delta_);
  c.write("eulerian/viscous_increment",
          std::span<const double>(d.data(), layout_.owned_faces().size() * layout_.dim()),
          layout_.face_block(), layout_.dim());
  guess_->save(c, layout_.face_block(), layout_.dim());
}

void Viscous::load(const Checkpoint& c) {
  WriteArray d(delta_);
  c.read("eulerian/viscous_increment",
         std::span<double>(d.data(), layout_.owned_faces().size() * layout_.dim()),
         layout_.face_block(), layout_.dim());
  guess_->load(c, layout_.face_block(), layout_.dim());
}

std::string Viscous::describe() const {
  return fmt::format("Crank–Nicolson, nu = {:g} m^2/s; CG + Jacobi to relative {:g}", nu_, rtol_);
}

}  // namespace parallax::eulerian
