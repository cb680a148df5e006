#pragma once
// Dimensions and Buckingham's pi theorem in exact rational arithmetic (seed notes §3.5).
// A scene's physical quantities (density, viscosity, velocity and length scales, gravity, wave
// number,
// ...) each have a dimension M^a L^b T^c. The dimension matrix D (3 x n) has rank r; its null
// space, computed exactly, spans the n - r independent dimensionless groups. Groups are named where
// a well-known one (Re, Fr, Ma, kA, ...) lies in that span; the rest are printed as products of
// powers.
#include <array>
#include <string>
#include <vector>

namespace parallax {

struct Scene;

class Rational {
 public:
  constexpr Rational(long n = 0) : num_(n), den_(1) {}
  Rational(long n, long d);  // normalised: gcd 1, den > 0; std::invalid_argument on d == 0
  long num() const { return num_; }
  long den() const { return den_; }
  double value() const { return static_cast<double>(num_) / static_cast<double>(den_); }
  std::string str() const;  // "3", "-1/2"
  friend Rational operator+(Rational a, Rational b);
  friend Rational operator-(Rational a, Rational b);
  friend Rational operator*(Rational a, Rational b);
  friend Rational operator/(Rational a, Rational b);
  Rational operator-() const { return Rational(-num_, den_); }
  friend bool operator==(Rational a, Rational b) { return a.num_ == b.num_ && a.den_ == b.den_; }
  bool is_zero() const { return num_ == 0; }

 private:
  long num_, den_;
};

// Exponents of mass, length and time.
struct Dimension {
  std::array<int, 3> mlt{0, 0, 0};
  std::string str() const;  // "kg m^-1 s^-2" style, "1" for dimensionless
  bool operator==(const Dimension&) const = default;
};

namespace dim {
inline constexpr Dimension none{{0, 0, 0}};
inline constexpr Dimension length{{0, 1, 0}};
inline constexpr Dimension time{{0, 0, 1}};
inline constexpr Dimension velocity{{0, 1, -1}};
inline constexpr Dimension acceleration{{0, 1, -2}};
inline constexpr Dimension density{{1, -3, 0}};
inline constexpr Dimension kinematic_viscosity{{0, 2, -1}};
inline constexpr Dimension pressure{{1, -1, -2}};
inline constexpr Dimension frequency{{0, 0, -1}};
inline constexpr Dimension wavenumber{{0, -1, 0}};
inline constexpr Dimension surface_tension{{1, 0, -2}};
}  // namespace dim

struct Quantity {
  std::string symbol;   // "rho", "nu", "U", "L", "g", "c0", "k", "A", "omega", "H", "D", "W"
  std::string meaning;  // "density", "lid velocity", ...
  Dimension dim;
  double value = 0.0;
};

struct PiGroup {
  std::string name;                 // "Re", "Fr", "kA", ... or "pi1"
  std::string formula;              // "U L / nu"
  std::string meaning;              // "Reynolds number"
  std::vector<Rational> exponents;  // one per quantity of the analysis, in its order
  double value = 0.0;
};

struct PiAnalysis {
  std::vector<Quantity> quantities;
  std::vector<std::vector<Rational>> matrix;  // 3 rows (M, L, T), one column per quantity
  int rank = 0;
  std::vector<std::vector<Rational>> null_space;  // n - rank basis vectors, integer-scaled
  std::vector<PiGroup> groups;                    // n - rank independent groups, named where known
};

// Rank and null space of a small rational matrix by exact Gauss–Jordan elimination.
int rational_rank(std::vector<std::vector<Rational>> rows);
std::vector<std::vector<Rational>> rational_null_space(
    const std::vector<std::vector<Rational>>& rows);

PiAnalysis buckingham(const std::vector<Quantity>& quantities);

// The physical quantities a scene has (see docs/scenes.md, "Dimensionless groups").
std::vector<Quantity> scene_quantities(const Scene& scene);

}  // namespace parallax
