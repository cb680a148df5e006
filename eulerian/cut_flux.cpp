#include "eulerian/cut_flux.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "core/errors.h"
#include "core/parallel.h"
#include "eulerian/immersed.h"

namespace parallax::eulerian {

namespace {

bool inside_any(const Vec& x, const std::vector<Body>& bodies) {
  for (const Body& b : bodies)
    if (inside(x, b)) return true;
  return false;
}

// The flux through one face as sum_k c_k u_k over faces of its component (ghosted entries).
struct Stencil {
  bool cut = false;
  std::vector<std::pair<long, double>> terms;
};

class FaceRules {
 public:
  FaceRules(const std::vector<Body>& bodies, const Layout& layout, const BoundaryConditions& bc)
      : bodies_(bodies), layout_(layout), bc_(bc), ghost_(layout.ghost_faces()) {}

  bool solid(int d, const int* f) const {
    return inside_any(layout_.face_point(d, f[0], f[1], f[2]), bodies_);
  }
  // A face whose velocity the projection moves: a momentum or outflow face outside the bodies.
  bool free(int d, const int* f) const { return projected(d, f) && !solid(d, f); }
  // A momentum or outflow face (inside a body or not).
  bool projected(int d, const int* f) const {
    for (int a = 0; a < layout_.dim(); ++a) {
      const Axis& ax = layout_.axis(a);
      if (!ax.bounded()) continue;
      const int top = a == d ? ax.n() : ax.n() - 1;
      if (f[a] < 0 || f[a] > top) return false;
      if (a == d && (f[a] == 0 || f[a] == ax.n())) {
        const Side s = static_cast<Side>(2 * a + (f[a] == 0 ? 0 : 1));
        if (!bc_.outflow(s)) return false;
      }
    }
    return true;
  }
  long entry(int d, const int* f) const { return ghost_.at(f[0], f[1], f[2]) * layout_.dim() + d; }

  // The open part of face (d, f) along the other axis t (2D), reconstructed as cut_flux.h says.
  Stencil stencil(int d, const int* f) const {
    Stencil s;
    const int t = 1 - d;
    const Axis& at = layout_.axis(t);
    const Vec x = layout_.face_point(d, f[0], f[1], f[2]);
    const double w = at.width(f[t]), half = 0.5 * w;
    const double depth = layout_.face_area(d, f[0], f[1], f[2]) / w;
    for (const Body& b : bodies_) {
      const double q = x[d] - b.center[d];
      if (std::abs(q) >= b.radius) continue;
      const double r = std::sqrt(b.radius * b.radius - q * q);
      const double lo = b.center[t] - r - x[t], hi = b.center[t] + r - x[t];
      if (hi <= -half || lo >= half) continue;
      s.cut = true;
      if (lo <= -half && hi >= half) return s;  // covered
      // The same component's face one step along t, if it is free (usable), and the distance.
      auto neighbour = [&](int side, long& e, double& distance) {
        int n[3] = {f[0], f[1], f[2]};
        n[t] += side;
        distance = side > 0 ? at.spacing(f[t] + 1) : -at.spacing(f[t]);
        if (!free(d, n)) return false;
        e = entry(d, n);
        return true;
      };
      if (!projected(d, f)) {
        throw InputError(fmt::format(
            "body '{}' cuts a face on the box's boundary: the eulerian option cut_cells needs "
            "every body inside the box",
            b.name));
      }
      long e = 0;
      double sd = 0.0;
      // The line through the wall (u = 0) at `wall` and the neighbour on `side`, over the open
      // piece between the wall and the face's end on that side.
      auto wall_piece = [&](int side, double wall) {
        if (!neighbour(side, e, sd)) return;
        const double length = side > 0 ? half - wall : wall + half;
        s.terms.push_back({e, depth * length * length / (2.0 * std::abs(sd - wall))});
      };
      if (!(lo < 0.0 && hi > 0.0)) {
        // Centre in the fluid: over the open piece that holds the centre, the line through u_f
        // and the neighbour away from the body; beyond the chord (when it ends inside the face),
        // the wall line of the other side.
        const bool body_above = lo >= 0.0;
        const double a = body_above ? -half : hi, c = body_above ? lo : half;
        const double quad = 0.5 * (c * c - a * a);
        if (neighbour(body_above ? -1 : 1, e, sd)) {
          s.terms.push_back({entry(d, f), depth * ((c - a) - quad / sd)});
          s.terms.push_back({e, depth * quad / sd});
        } else {
          s.terms.push_back({entry(d, f), depth * (c - a)});
        }
        if (body_above && hi < half) wall_piece(1, hi);
        if (!body_above && lo > -half) wall_piece(-1, lo);
        return s;
      }
      // Centre in the body: the wall line per open piece.
      if (lo > -half) wall_piece(-1, lo);
      if (hi < half) wall_piece(1, hi);
      return s;
    }
    return s;
  }

 private:
  const std::vector<Body>& bodies_;
  const Layout& layout_;
  const BoundaryConditions& bc_;
  Strides ghost_;
};

}  // namespace

CutFluxes::CutFluxes(const std::vector<Body>& bodies, const Layout& layout,
                     const BoundaryConditions& bc, double small_fraction)
    : merge_(small_fraction) {
  if (layout.dim() != 2) throw InputError("cut-cell fluxes are implemented in 2D only");
  // With no outflow the pressure is fixed by its mean over every cell, which the decoupled rows
  // of the cells inside the bodies would spoil: refused rather than handled.
  if (!bc.any_outflow()) {
    throw InputError(
        "the eulerian option cut_cells needs an outflow side (the pressure's level is fixed "
        "there)");
  }
  const int dim = layout.dim();
  const FaceRules rules(bodies, layout, bc);
  const Strides cells_owned(layout.owned_cells()), cells_ghosted(layout.ghost_cells());
  const Strides faces_owned(layout.owned_faces());

  PX_PETSC(DMCreateGlobalVector(layout.face_dm(), inverse_volume_.out()));
  work_ = duplicate(inverse_volume_);
  momentum_inverse_volume_ = duplicate(inverse_volume_);
  // The mass of each free face, W_k = sum over the faces g whose flux it carries of c_gk delta_g
  // (delta_g the distance between the centres across g): then -W^-1 B^T p is the exact gradient
  // of a linear p; W = V_f on a face no body cuts. Each owned face adds its share once; and each
  // owned cut face keeps its flux stencil for the transporting velocity (the stencil lies within
  // the ghost layer).
  VecHandle mass_local;
  PX_PETSC(DMCreateLocalVector(layout.face_dm(), mass_local.out()));
  PX_PETSC(VecZeroEntries(mass_local));
  {
    WriteArray m(mass_local);
    for (int d = 0; d < dim; ++d) {
      for_each(layout.owned_faces(), [&](int i, int j, int k) {
        const int f[3] = {i, j, k};
        for (int a = 0; a < dim; ++a) {
          const Axis& ax = layout.axis(a);
          if (ax.bounded() && f[a] > (a == d ? ax.n() : ax.n() - 1)) return;  // ghost entry
        }
        const Stencil s = rules.stencil(d, f);
        if (!s.cut) {
          if (rules.free(d, f)) m[rules.entry(d, f)] += layout.face_volume(d, i, j, k);
          return;
        }
        const double area = layout.face_area(d, i, j, k);
        const double delta = layout.face_volume(d, i, j, k) / area;
        Flux flux;
        flux.face = faces_owned.at(i, j, k) * dim + d;
        for (const auto& [e, c] : s.terms) {
          m[e] += c * delta;
          flux.terms.push_back({e, c / area});
        }
        fluxes_.push_back(std::move(flux));
      });
    }
  }
  PX_PETSC(VecZeroEntries(inverse_volume_));
  PX_PETSC(DMLocalToGlobal(layout.face_dm(), mass_local, ADD_VALUES, inverse_volume_));
  PX_PETSC(VecZeroEntries(momentum_inverse_volume_));
  {
    WriteArray v(inverse_volume_), vm(momentum_inverse_volume_);
    for (int d = 0; d < dim; ++d) {
      for_each(layout.owned_faces(), [&](int i, int j, int k) {
        const int f[3] = {i, j, k};
        const long e = faces_owned.at(i, j, k) * dim + d;
        v[e] = rules.free(d, f) && v[e] > 0.0 ? 1.0 / v[e] : 0.0;
      });
      for_each(layout.momentum_faces(d), [&](int i, int j, int k) {
        const long e = faces_owned.at(i, j, k) * dim + d;
        vm[e] = v[e];
      });
    }
  }

  PetscInt owned_faces = 0;
  PX_PETSC(VecGetLocalSize(inverse_volume_, &owned_faces));
  PX_PETSC(MatCreateAIJ(world(), layout.owned_cells().size(), owned_faces, PETSC_DETERMINE,
                        PETSC_DETERMINE, 12, nullptr, 12, nullptr, b_.out()));
  ISLocalToGlobalMapping lc, lf;
  PX_PETSC(DMGetLocalToGlobalMapping(layout.cell_dm(), &lc));
  PX_PETSC(DMGetLocalToGlobalMapping(layout.face_dm(), &lf));
  PX_PETSC(MatSetLocalToGlobalMapping(b_, lc, lf));
  // A merge target collects the rows of its small cells: more entries than preallocated.
  PX_PETSC(MatSetOption(b_, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
  // Small cut cells (open coefficient sum below `small_fraction` of the perimeter) are merged
  // with the neighbour across their most open face, or, while that one is small too, with the
  // first one that is not along the most open faces (at most three steps, on this rank only: a
  // small cell whose chain leaves the rank stays unmerged). The two share one flux balance and
  // one pressure, so that no pressure is determined by a sliver's flux alone; the face between
  // them carries no pressure force, as inside any cell.
  auto openness = [&](const int* c, int& best_axis, int& best_side) {
    double open = 0.0, full = 0.0, best = 0.0;
    for (int d = 0; d < dim; ++d) {
      for (int side = 0; side < 2; ++side) {
        int f[3] = {c[0], c[1], c[2]};
        f[d] += side;
        const double area = layout.face_area(d, f[0], f[1], f[2]);
        full += area;
        const Stencil st = rules.stencil(d, f);
        double o = area;
        if (st.cut) {
          o = 0.0;
          for (const auto& term : st.terms) o += std::abs(term.second);
        }
        open += o;
        if (o > best) best = o, best_axis = d, best_side = side;
      }
    }
    return open / full;
  };
  const IndexBox owned_box = layout.owned_cells();
  auto owned_cell = [&](const int* c) {
    for (int a = 0; a < dim; ++a)
      if (c[a] < owned_box.lo[a] || c[a] >= owned_box.hi[a]) return false;
    return true;
  };
  // The row of B each owned cell's fluxes go to (ghosted cell index): its own, or its partner's.
  std::vector<PetscInt> row_of(layout.owned_cells().size());
  for_each(layout.owned_cells(), [&](int i, int j, int k) {
    row_of[cells_owned.at(i, j, k)] = cells_ghosted.at(i, j, k);
  });
  if (small_fraction > 0.0) {
    for_each(layout.owned_cells(), [&](int i, int j, int k) {
      int c[3] = {i, j, k}, a = 0, side = 0;
      const double o = openness(c, a, side);
      if (o <= 0.0 || o >= small_fraction) return;
      for (int hop = 0; hop < 3; ++hop) {
        int n[3] = {c[0], c[1], c[2]};
        n[a] += side ? 1 : -1;
        if (!owned_cell(n)) return;
        int na = 0, nside = 0;
        const double on = openness(n, na, nside);
        if (on >= small_fraction) {
          row_of[cells_owned.at(i, j, k)] = cells_ghosted.at(n[0], n[1], n[2]);
          merges_.push_back({cells_owned.at(i, j, k), cells_owned.at(n[0], n[1], n[2]),
                             layout.cell_volume(i, j, k), layout.cell_volume(n[0], n[1], n[2])});
          return;
        }
        c[0] = n[0], c[1] = n[1], c[2] = n[2], a = na, side = nside;
      }
    });
  }
  for_each(layout.owned_cells(), [&](int i, int j, int k) {
    const PetscInt row = row_of[cells_owned.at(i, j, k)];
    const double volume = layout.cell_volume(i, j, k);
    for (int d = 0; d < dim; ++d) {
      for (int side = 0; side < 2; ++side) {
        int f[3] = {i, j, k};
        f[d] += side;
        const double sign = side ? 1.0 : -1.0;
        const Stencil s = rules.stencil(d, f);
        if (!s.cut) {
          if (!rules.free(d, f)) continue;
          const PetscInt col = rules.entry(d, f);
          const double v = sign * layout.face_area(d, f[0], f[1], f[2]);
          PX_PETSC(MatSetValuesLocal(b_, 1, &row, 1, &col, &v, ADD_VALUES));
          continue;
        }
        // The staircase's flux, which the divergence D u already holds, is taken back.
        if (rules.free(d, f)) {
          terms_.push_back({cells_owned.at(i, j, k), volume, rules.entry(d, f),
                            -sign * layout.face_area(d, f[0], f[1], f[2])});
        }
        for (const auto& [e, c] : s.terms) {
          terms_.push_back({cells_owned.at(i, j, k), volume, e, sign * c});
          const PetscInt col = e;
          const double v = sign * c;
          PX_PETSC(MatSetValuesLocal(b_, 1, &row, 1, &col, &v, ADD_VALUES));
        }
      }
    }
  });
  PX_PETSC(MatAssemblyBegin(b_, MAT_FINAL_ASSEMBLY));
  PX_PETSC(MatAssemblyEnd(b_, MAT_FINAL_ASSEMBLY));
}

long CutFluxes::merged_cells() const {
  return sum_all(static_cast<long>(merges_.size()));
}

void CutFluxes::transport_velocity(const double* u, double* w) const {
  for (const Flux& f : fluxes_) {
    double v = 0.0;
    for (const auto& [e, c] : f.terms) v += c * u[e];
    w[f.face] = v;
  }
}

void CutFluxes::add_divergence(const double* u, double* div) const {
  for (const Term& t : terms_) div[t.cell] += t.flux * u[t.face] / t.volume;
  for (const Merge& m : merges_) {
    div[m.target] += div[m.cell] * m.volume / m.target_volume;
    div[m.cell] = 0.0;
  }
}

void CutFluxes::share_merged(PetscVec phi) const {
  if (merges_.empty()) return;
  WriteArray p(phi);
  for (const Merge& m : merges_) p[m.cell] = p[m.target];
}

MatHandle CutFluxes::poisson_matrix() const {
  MatHandle scaled, transposed, m;
  PX_PETSC(MatDuplicate(b_, MAT_COPY_VALUES, scaled.out()));
  VecHandle root = duplicate(inverse_volume_);
  PX_PETSC(VecCopy(inverse_volume_, root));
  PX_PETSC(VecSqrtAbs(root));
  PX_PETSC(MatDiagonalScale(scaled, nullptr, root));
  PX_PETSC(MatTranspose(scaled, MAT_INITIAL_MATRIX, transposed.out()));
  PX_PETSC(MatMatMult(scaled, transposed, MAT_INITIAL_MATRIX, PETSC_DEFAULT, m.out()));
  // Empty rows (cells inside a body, and merged cells, whose balance is their partner's): phi = 0
  // there, decoupled (share_merged then gives a merged cell its partner's value).
  VecHandle diagonal;
  PX_PETSC(MatCreateVecs(m, nullptr, diagonal.out()));
  PX_PETSC(MatGetDiagonal(m, diagonal));
  PX_PETSC(MatSetOption(m, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
  {
    ReadArray dg(diagonal);
    PetscInt start = 0, end = 0;
    PX_PETSC(MatGetOwnershipRange(m, &start, &end));
    for (PetscInt r = start; r < end; ++r) {
      if (dg[r - start] != 0.0) continue;
      const double one = 1.0;
      PX_PETSC(MatSetValues(m, 1, &r, 1, &r, &one, INSERT_VALUES));
    }
  }
  PX_PETSC(MatAssemblyBegin(m, MAT_FINAL_ASSEMBLY));
  PX_PETSC(MatAssemblyEnd(m, MAT_FINAL_ASSEMBLY));
  return m;
}

void CutFluxes::add_gradient(PetscVec p, double scale, PetscVec out) const {
  PX_PETSC(MatMultTranspose(b_, p, work_));
  PX_PETSC(VecPointwiseMult(work_, work_, momentum_inverse_volume_));
  PX_PETSC(VecAXPY(out, -scale, work_));
}

void CutFluxes::correct(PetscVec phi, double dt, PetscVec u) const {
  PX_PETSC(MatMultTranspose(b_, phi, work_));
  PX_PETSC(VecPointwiseMult(work_, work_, inverse_volume_));
  PX_PETSC(VecAXPY(u, dt, work_));
}

std::string CutFluxes::describe() const {
  return fmt::format("cut-cell fluxes (cells less open than {:g} merged)", merge_);
}

}  // namespace parallax::eulerian
