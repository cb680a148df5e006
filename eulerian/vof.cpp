#include "eulerian/vof.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>

#include "core/parallel.h"

namespace parallax::eulerian {

namespace {

// Below this distance from 0 or 1 a cell is full or empty: its flux is c times the swept volume,
// which moves the same liquid to within the distance and needs no plane.
constexpr double kFull = 1e-12;
constexpr int kGhostLayers = 3;

// The layout's cells with the same ownership, three ghost layers and the box stencil (the Youngs
// normal reads the diagonal neighbours, a height function three cells up and down).
DmHandle fraction_dm(const Layout& layout) {
  DM cells = layout.cell_dm();
  PetscInt n[3], m[3];
  DMBoundaryType bt[3];
  PX_PETSC(DMDAGetInfo(cells, nullptr, &n[0], &n[1], &n[2], &m[0], &m[1], &m[2], nullptr, nullptr,
                       &bt[0], &bt[1], &bt[2], nullptr));
  const PetscInt* l[3] = {nullptr, nullptr, nullptr};
  PX_PETSC(DMDAGetOwnershipRanges(cells, &l[0], &l[1], &l[2]));
  for (int a = 0; a < layout.dim(); ++a) {
    for (PetscInt r = 0; r < m[a]; ++r) {
      if (l[a][r] < kGhostLayers) {
        throw std::runtime_error(fmt::format(
            "volume of fluid: a rank holds {} cells along {}; the reconstruction and the height "
            "functions read {} cells beyond each side (at least {} per rank and axis)",
            l[a][r], "xyz"[a], kGhostLayers, kGhostLayers));
      }
    }
  }
  DmHandle da;
  if (layout.dim() == 2) {
    PX_PETSC(DMDACreate2d(world(), bt[0], bt[1], DMDA_STENCIL_BOX, n[0], n[1], m[0], m[1], 1,
                          kGhostLayers, l[0], l[1], da.out()));
  } else {
    PX_PETSC(DMDACreate3d(world(), bt[0], bt[1], bt[2], DMDA_STENCIL_BOX, n[0], n[1], n[2], m[0],
                          m[1], m[2], 1, kGhostLayers, l[0], l[1], l[2], da.out()));
  }
  PX_PETSC(DMSetUp(da));
  return da;
}

double fraction_in(const std::function<double(const Vec&)>& inside, const Vec& lo, const Vec& hi,
                   int dim, int depth) {
  const int corners = 1 << dim;
  double phi[8];
  int wet = 0;
  for (int c = 0; c < corners; ++c) {
    Vec x = lo;
    for (int a = 0; a < dim; ++a) {
      if (c & (1 << a)) x[a] = hi[a];
    }
    phi[c] = inside(x);
    if (phi[c] < 0.0) ++wet;
  }
  const Vec centre = 0.5 * (lo + hi);
  const double phi_c = inside(centre);
  const bool centre_wet = phi_c < 0.0;
  if ((wet == corners && centre_wet) || (wet == 0 && !centre_wet)) return wet == 0 ? 0.0 : 1.0;
  if (depth == 0) {
    // The function taken as linear over the box: its mean slope along each axis from the
    // corners, its value at the centre; the share below zero is then a plane's (exact for one).
    plic::Normal m{0.0, 0.0, 0.0};
    double alpha = -phi_c;
    for (int a = 0; a < dim; ++a) {
      double rise = 0.0;
      for (int c = 0; c < corners; ++c) {
        if (c & (1 << a)) rise += phi[c] - phi[c & ~(1 << a)];
      }
      m[a] = rise / (corners / 2);  // the change across the box along a
      alpha += 0.5 * m[a];
    }
    if (std::abs(m[0]) + std::abs(m[1]) + std::abs(m[2]) == 0.0) return centre_wet ? 1.0 : 0.0;
    return plic::volume(m, alpha);
  }
  double sum = 0.0;
  for (int c = 0; c < corners; ++c) {
    Vec a_lo = lo, a_hi = centre;
    for (int a = 0; a < dim; ++a) {
      if (c & (1 << a)) a_lo[a] = centre[a], a_hi[a] = hi[a];
    }
    sum += fraction_in(inside, a_lo, a_hi, dim, depth - 1);
  }
  return sum / corners;
}

}  // namespace

double sampled_fraction(const std::function<double(const Vec&)>& inside, const Vec& lo,
                        const Vec& hi, int dim, int depth) {
  return fraction_in(inside, lo, hi, dim, depth);
}

VolumeOfFluid::VolumeOfFluid(const Layout& layout) : layout_(layout), dm_(fraction_dm(layout)) {
  PX_PETSC(DMCreateGlobalVector(dm_, c_.out()));
  PX_PETSC(DMCreateLocalVector(dm_, c_local_.out()));
  PX_PETSC(VecZeroEntries(c_));
  owned_ = dmda_box(dm_, false);
  ghosted_ = dmda_box(dm_, true);
  planes_.assign(static_cast<std::size_t>(ghosted_.size()), {0.0, 0.0, 0.0, 0.0});
  start_.assign(static_cast<std::size_t>(owned_.size()), 0.0);
  next_ = start_;
  refresh();
}

void VolumeOfFluid::set(const std::function<double(const Vec& lo, const Vec& hi)>& fraction) {
  {
    WriteArray c(c_);
    const Strides at(owned_);
    for_each(owned_, [&](int i, int j, int k) {
      const int idx[3] = {i, j, k};
      Vec lo = Vec::Zero(), hi = Vec::Zero();
      for (int a = 0; a < layout_.dim(); ++a) {
        lo[a] = layout_.axis(a).face(idx[a]);
        hi[a] = layout_.axis(a).face(idx[a] + 1);
      }
      c[at.at(i, j, k)] = fraction(lo, hi);
    });
  }
  refresh();
}

void VolumeOfFluid::refresh() {
  PX_PETSC(DMGlobalToLocal(dm_, c_, INSERT_VALUES, c_local_));
  WriteArray c(c_local_);
  const Strides at(ghosted_);
  for (int a = 0; a < layout_.dim(); ++a) {
    if (!layout_.axis(a).bounded()) continue;
    const int n = layout_.axis(a).n();
    // Ghost layer g beyond a wall is the mirror image of the g-th cell inside.
    auto mirror = [&](int ghost, int inside) {
      IndexBox layer = ghosted_;
      layer.lo[a] = ghost, layer.hi[a] = ghost + 1;
      if (ghost < ghosted_.lo[a] || ghost >= ghosted_.hi[a]) return;
      for_each(layer, [&](int i, int j, int k) {
        int src[3] = {i, j, k};
        src[a] = inside;
        c[at.at(i, j, k)] = c[at.at(src[0], src[1], src[2])];
      });
    };
    for (int g = 1; g <= kGhostLayers; ++g) {
      if (ghosted_.lo[a] < 0) mirror(-g, g - 1);
      if (ghosted_.hi[a] > n) mirror(n - 1 + g, n - g);
    }
  }
}

void VolumeOfFluid::reconstruct(const IndexBox& cells) {
  ReadArray c(c_local_);
  const Strides at(ghosted_);
  const int dim = layout_.dim();
  int reach[3] = {0, 0, 0};
  for (int a = 0; a < dim; ++a) reach[a] = 1;
  for_each(cells, [&](int i, int j, int k) {
    const long centre = at.at(i, j, k);
    auto& plane = planes_[static_cast<std::size_t>(centre)];
    plane = {0.0, 0.0, 0.0, 0.0};
    const double value = c[centre];
    if (value <= kFull || value >= 1.0 - kFull) return;
    // Youngs: minus the gradient in the cell's own units, each component the 1-2-1 weighted sum of
    // the differences across the cell (the common factor drops out of the plane).
    plic::Normal m{0.0, 0.0, 0.0};
    for (int dk = -reach[2]; dk <= reach[2]; ++dk) {
      for (int dj = -reach[1]; dj <= reach[1]; ++dj) {
        for (int di = -reach[0]; di <= reach[0]; ++di) {
          const double w = (2 - std::abs(di)) * (2 - std::abs(dj)) * (2 - std::abs(dk));
          const double v = w * c[centre + di * at.step[0] + dj * at.step[1] + dk * at.step[2]];
          m[0] -= di * v, m[1] -= dj * v, m[2] -= dk * v;
        }
      }
    }
    if (std::abs(m[0]) + std::abs(m[1]) + std::abs(m[2]) == 0.0) return;
    plane = {m[0], m[1], m[2], plic::plane_constant(m, value)};
  });
}

void VolumeOfFluid::sweep(int a, const double* u, double dt) {
  const int dim = layout_.dim();
  const Axis& axis = layout_.axis(a);
  const Strides at(ghosted_), owned(owned_), faces(layout_.ghost_faces());
  {
    IndexBox cells = owned_;  // the upwind planes of the faces on the rank's edge
    cells.lo[a] = std::max(cells.lo[a] - 1, ghosted_.lo[a]);
    cells.hi[a] = std::min(cells.hi[a] + 1, ghosted_.hi[a]);
    reconstruct(cells);
  }
  ReadArray c(c_local_);
  // The liquid's volume per unit face area through the lower face of each owned cell and the
  // upper face of the last: from the upwind cell, the slab its face velocity sweeps in dt.
  IndexBox face_box = owned_;
  face_box.hi[a] += 1;
  const Strides face_at(face_box);
  std::vector<double> flux(static_cast<std::size_t>(face_box.size()));
  auto slab = [&](long cell, double lo, double hi) {
    const auto& p = planes_[static_cast<std::size_t>(cell)];
    if (p[0] == 0.0 && p[1] == 0.0 && p[2] == 0.0) return c[cell] * (hi - lo);
    return plic::slab_volume({p[0], p[1], p[2]}, p[3], a, lo, hi);
  };
  for_each(face_box, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const double velocity = u[faces.at(i, j, k) * dim + a];
    double g = 0.0;
    if (velocity != 0.0) {
      const bool forward = velocity > 0.0;
      const int upwind = forward ? idx[a] - 1 : idx[a];
      const double w = axis.width(upwind);
      const double s = std::abs(velocity) * dt / w;
      if (s > 1.0) {
        throw std::runtime_error(fmt::format(
            "volume of fluid: the face velocity {:g} m/s sweeps {:g} cells in dt = {:g} s "
            "(at most 1; the scheme's bound is sum |u| dt / w <= 1/2)",
            velocity, s, dt));
      }
      const long cell = at.at(i, j, k) - (forward ? at.step[a] : 0);
      g = forward ? w * slab(cell, 1.0 - s, 1.0) : -w * slab(cell, 0.0, s);
    }
    flux[static_cast<std::size_t>(face_at.at(i, j, k))] = g;
  });
  for_each(owned_, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long o = owned.at(i, j, k);
    const long lower = face_at.at(i, j, k), upper = lower + face_at.step[a];
    const long f = faces.at(i, j, k) * dim + a, g = f + faces.step[a] * dim;
    const double w = axis.width(idx[a]);
    const double compression = start_[static_cast<std::size_t>(o)] > 0.5 ? 1.0 : 0.0;
    next_[static_cast<std::size_t>(o)] =
        c[at.at(i, j, k)] -
        (flux[static_cast<std::size_t>(upper)] - flux[static_cast<std::size_t>(lower)]) / w +
        compression * (u[g] - u[f]) * dt / w;
  });
}

void VolumeOfFluid::advect(const double* u_local, double dt) {
  {
    ReadArray c(c_);
    std::copy(c.data(), c.data() + start_.size(), start_.begin());
  }
  const int dim = layout_.dim();
  for (int s = 0; s < dim; ++s) {
    sweep(steps_ % 2 == 0 ? s : dim - 1 - s, u_local, dt);
    {
      WriteArray c(c_);
      std::copy(next_.begin(), next_.end(), c.data());
    }
    refresh();
  }
  ++steps_;
}

double VolumeOfFluid::stable_dt(const double* u) const {
  const int dim = layout_.dim();
  const Strides faces(layout_.ghost_faces());
  double rate = 0.0;
  for_each(owned_, [&](int i, int j, int k) {
    const int idx[3] = {i, j, k};
    const long f = faces.at(i, j, k) * dim;
    double sum = 0.0;
    for (int a = 0; a < dim; ++a) {
      const double speed = std::max(std::abs(u[f + a]), std::abs(u[f + faces.step[a] * dim + a]));
      sum += speed / layout_.axis(a).width(idx[a]);
    }
    rate = std::max(rate, sum);
  });
  rate = max_all(rate);
  return rate > 0.0 ? 0.5 / rate : std::numeric_limits<double>::infinity();
}

double VolumeOfFluid::liquid_volume() const {
  ReadArray c(c_);
  const Strides at(owned_);
  double sum = 0.0;
  for_each(owned_,
           [&](int i, int j, int k) { sum += c[at.at(i, j, k)] * layout_.cell_volume(i, j, k); });
  return sum_all(sum);
}

std::array<double, 2> VolumeOfFluid::range() const {
  ReadArray c(c_);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t n = 0; n < start_.size(); ++n) lo = std::min(lo, c[static_cast<long>(n)]);
  for (std::size_t n = 0; n < start_.size(); ++n) hi = std::max(hi, c[static_cast<long>(n)]);
  return {min_all(lo), max_all(hi)};
}

double VolumeOfFluid::distance(PetscVec other) const {
  ReadArray c(c_), o(other);
  const Strides at(owned_);
  double sum = 0.0;
  for_each(owned_, [&](int i, int j, int k) {
    const long n = at.at(i, j, k);
    sum += std::abs(c[n] - o[n]) * layout_.cell_volume(i, j, k);
  });
  return sum_all(sum);
}

std::string VolumeOfFluid::describe() const {
  return "geometric volume of fluid: PLIC with Youngs normals, Weymouth–Yue split advection "
         "(conservative; bounded for sum |u| dt / w <= 1/2)";
}

void VolumeOfFluid::save(Checkpoint& c) const {
  ReadArray v(c_);
  c.write("eulerian/volume_fraction", std::span<const double>(v.data(), start_.size()),
          layout_.cell_block());
  c.write("eulerian/volume_fraction_steps", steps_);
}

void VolumeOfFluid::load(const Checkpoint& c) {
  {
    WriteArray v(c_);
    c.read("eulerian/volume_fraction", std::span<double>(v.data(), start_.size()),
           layout_.cell_block());
  }
  steps_ = c.integer("eulerian/volume_fraction_steps");
  refresh();
}

}  // namespace parallax::eulerian
