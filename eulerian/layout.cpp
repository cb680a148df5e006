#include "eulerian/layout.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/errors.h"
#include "core/parallel.h"

namespace parallax::eulerian {

long IndexBox::size() const {
  if (empty()) return 0;
  return static_cast<long>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
}

IndexBox IndexBox::intersect(const IndexBox& o) const {
  IndexBox r;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = std::max(lo[a], o.lo[a]);
    r.hi[a] = std::min(hi[a], o.hi[a]);
  }
  return r;
}

Strides::Strides(const IndexBox& b) : box(b) {
  step[1] = b.hi[0] - b.lo[0];
  step[2] = step[1] * (b.hi[1] - b.lo[1]);
}

Axis::Axis(const std::vector<double>& faces, bool periodic, bool active)
    : n_(static_cast<int>(faces.size()) - 1), periodic_(periodic), active_(active) {
  const int n = n_;
  width_.resize(n + 2);
  for (int i = 0; i < n; ++i) width_[i + 1] = faces[i + 1] - faces[i];
  width_[0] = periodic ? width_[n] : width_[1];
  width_[n + 1] = periodic ? width_[1] : width_[n];
  face_.resize(n + 3);
  for (int i = 0; i <= n; ++i) face_[i + 1] = faces[i];
  face_[0] = faces[0] - width_[0];
  face_[n + 2] = faces[n] + width_[n + 1];
  centre_.resize(n + 2);
  for (int i = -1; i <= n; ++i) centre_[i + 1] = 0.5 * (face(i) + face(i + 1));
  spacing_.assign(n + 3, 0.0);
  for (int i = 0; i <= n; ++i) spacing_[i + 1] = centre(i) - centre(i - 1);
  spacing_[0] = spacing_[1];
  spacing_[n + 2] = spacing_[n + 1];
}

namespace {

struct Decomposition {
  PetscInt ranks[3] = {1, 1, 1};
  std::array<std::vector<PetscInt>, 3> counts;
};

DmHandle create_dmda(int dim, const std::array<DMBoundaryType, 3>& bt, DMDAStencilType stencil,
                     const std::array<PetscInt, 3>& n, const Decomposition& dec, PetscInt dof) {
  DmHandle da;
  const PetscInt* l[3];
  for (int a = 0; a < 3; ++a) l[a] = dec.counts[a].empty() ? nullptr : dec.counts[a].data();
  if (dim == 2) {
    PX_PETSC(DMDACreate2d(world(), bt[0], bt[1], stencil, n[0], n[1], dec.ranks[0], dec.ranks[1],
                          dof, 1, l[0], l[1], da.out()));
  } else {
    PX_PETSC(DMDACreate3d(world(), bt[0], bt[1], bt[2], stencil, n[0], n[1], n[2], dec.ranks[0],
                          dec.ranks[1], dec.ranks[2], dof, 1, l[0], l[1], l[2], da.out()));
  }
  return da;
}

}  // namespace

int halvings(PetscInt n) {
  int q = 0;
  while (halvable(n)) n /= 2, ++q;
  return q;
}

// PETSc's own split (n / parts, the remainder spread) leaves odd counts after a level or two; the
// hierarchy stops there, and its coarsest grid, solved densely, holds 4 or 16 times the cells (DFG
// 2D-2 at D/32 on 2 ranks: 38 x 18 instead of 19 x 9, the pressure solve 1.5 times slower than on
// one rank).
std::vector<PetscInt> coarsenable_counts(PetscInt n, PetscInt parts, int depth) {
  for (int q = depth; q >= 1; --q) {
    const PetscInt block = PetscInt{1} << q, blocks = n / block;
    if (n % block != 0 || blocks < parts) continue;
    const PetscInt most = blocks / parts + (blocks % parts ? 1 : 0);
    if (static_cast<double>(most * parts) > 1.1 * static_cast<double>(blocks)) continue;
    std::vector<PetscInt> counts(static_cast<std::size_t>(parts), blocks / parts * block);
    for (PetscInt r = 0; r < blocks % parts; ++r) counts[static_cast<std::size_t>(r)] += block;
    return counts;
  }
  return {};
}

int Axis::cell(double x) const {
  int lo = 0, hi = n_;  // faces lo .. hi bracket x
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (face(mid) <= x ? lo : hi) = mid;
  }
  return lo;
}

IndexBox dmda_box(DM dm, bool ghosted) {
  PetscInt s[3], m[3];
  if (ghosted) {
    PX_PETSC(DMDAGetGhostCorners(dm, &s[0], &s[1], &s[2], &m[0], &m[1], &m[2]));
  } else {
    PX_PETSC(DMDAGetCorners(dm, &s[0], &s[1], &s[2], &m[0], &m[1], &m[2]));
  }
  IndexBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = static_cast<int>(s[a]);
    b.hi[a] = static_cast<int>(s[a] + m[a]);
  }
  return b;
}

Layout::Layout(const CartesianGrid& grid, const Domain& domain,
               const std::vector<PetscInt>& slab_counts)
    : dim_(grid.dim()), grid_(grid) {
  std::array<DMBoundaryType, 3> bt{DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE};
  std::array<PetscInt, 3> n{1, 1, 1}, nf{1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    const bool active = a < dim_;
    const bool periodic = !active || domain.periodic(a);
    axes_[a] = Axis(grid.faces(a), periodic, active);
    n[a] = nf[a] = axes_[a].n();
    if (axes_[a].bounded()) nf[a] += 1;
    if (active) bt[a] = periodic ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_GHOSTED;
  }
  Decomposition dec;
  for (int a = 0; a < dim_; ++a) dec.ranks[a] = PETSC_DECIDE;
  if (!slab_counts.empty()) {
    for (int a = 0; a < dim_; ++a) dec.ranks[a] = 1;
    dec.ranks[dim_ - 1] = ranks();
    dec.counts[dim_ - 1] = slab_counts;
  } else if (ranks() > 1) {
    // PETSc's process grid, with ownership ranges that keep the multigrid hierarchy as deep as
    // on one rank (the depth every axis allows, the smallest of them).
    DmHandle probe = create_dmda(dim_, bt, DMDA_STENCIL_STAR, n, dec, 1);
    PX_PETSC(DMSetUp(probe));
    PetscInt m[3];
    PX_PETSC(DMDAGetInfo(probe, nullptr, nullptr, nullptr, nullptr, &m[0], &m[1], &m[2], nullptr,
                         nullptr, nullptr, nullptr, nullptr, nullptr));
    int depth = 64;
    for (int a = 0; a < dim_; ++a) depth = std::min(depth, halvings(n[a]));
    for (int a = 0; a < dim_; ++a) {
      dec.ranks[a] = m[a];
      if (m[a] > 1) dec.counts[a] = coarsenable_counts(n[a], m[a], depth);
    }
  }
  cells_ = create_dmda(dim_, bt, DMDA_STENCIL_STAR, n, dec, 1);
  PX_PETSC(DMSetUp(cells_));
  // The faces follow the cells' ownership; the last rank of a bounded axis also owns face n.
  PetscInt m[3];
  PX_PETSC(DMDAGetInfo(cells_, nullptr, nullptr, nullptr, nullptr, &m[0], &m[1], &m[2], nullptr,
                       nullptr, nullptr, nullptr, nullptr, nullptr));
  const PetscInt* l[3] = {nullptr, nullptr, nullptr};
  PX_PETSC(DMDAGetOwnershipRanges(cells_, &l[0], &l[1], &l[2]));
  Decomposition faces;
  for (int a = 0; a < dim_; ++a) {
    faces.ranks[a] = m[a];
    faces.counts[a].assign(l[a], l[a] + m[a]);
    if (axes_[a].bounded()) faces.counts[a].back() += 1;
  }
  faces_ = create_dmda(dim_, bt, DMDA_STENCIL_BOX, nf, faces, dim_);
  PX_PETSC(DMSetUp(faces_));
  owned_cells_ = dmda_box(cells_, false), ghost_cells_ = dmda_box(cells_, true);
  owned_faces_ = dmda_box(faces_, false), ghost_faces_ = dmda_box(faces_, true);
}

IndexBox Layout::domain_faces(int d) const {
  IndexBox b;
  for (int a = 0; a < dim_; ++a) {
    b.lo[a] = 0;
    b.hi[a] = axes_[a].n() + (a == d && axes_[a].bounded() ? 1 : 0);
  }
  return b.intersect(owned_faces_);
}

IndexBox Layout::momentum_faces(int d) const {
  IndexBox b = domain_faces(d);
  if (axes_[d].bounded()) {
    b.lo[d] = std::max(b.lo[d], 1);
    b.hi[d] = std::min(b.hi[d], axes_[d].n());
  }
  return b;
}

double Layout::face_area(int d, int i, int j, int k) const {
  const int idx[3] = {i, j, k};
  double area = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (a != d) area *= axes_[a].width(idx[a]);
  }
  return area;
}

double Layout::cell_volume(int i, int j, int k) const {
  return axes_[0].width(i) * axes_[1].width(j) * axes_[2].width(k);
}

double Layout::face_volume(int d, int i, int j, int k) const {
  const int idx[3] = {i, j, k};
  const Axis& ax = axes_[d];
  double length = ax.spacing(idx[d]);
  if (ax.bounded() && idx[d] == 0) length = 0.5 * ax.width(0);
  if (ax.bounded() && idx[d] == ax.n()) length = 0.5 * ax.width(ax.n() - 1);
  return length * face_area(d, i, j, k);
}

Vec Layout::face_point(int d, int i, int j, int k) const {
  const int idx[3] = {i, j, k};
  Vec x = Vec::Zero();
  for (int a = 0; a < dim_; ++a) x[a] = a == d ? axes_[a].face(idx[a]) : axes_[a].centre(idx[a]);
  return x;
}

Vec Layout::cell_point(int i, int j, int k) const {
  const int idx[3] = {i, j, k};
  Vec x = Vec::Zero();
  for (int a = 0; a < dim_; ++a) x[a] = axes_[a].centre(idx[a]);
  return x;
}

Block Layout::cell_block() const {
  Block b;
  for (int a = 0; a < 3; ++a) {
    b.global[a] = axes_[a].n();
    b.start[a] = owned_cells_.lo[a];
    b.count[a] = owned_cells_.hi[a] - owned_cells_.lo[a];
  }
  return b;
}

Block Layout::face_block() const {
  Block b;
  for (int a = 0; a < 3; ++a) {
    b.global[a] = axes_[a].n() + (axes_[a].bounded() ? 1 : 0);
    b.start[a] = owned_faces_.lo[a];
    b.count[a] = owned_faces_.hi[a] - owned_faces_.lo[a];
  }
  return b;
}

long Layout::cell_count() const {
  return static_cast<long>(axes_[0].n()) * axes_[1].n() * axes_[2].n();
}

}  // namespace parallax::eulerian
