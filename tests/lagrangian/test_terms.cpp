// The terms the lagrangian solver lists are those its dynamics built (rattle.h, terms.h): each
// component describes itself, so `parallax info` (an unstarted solver) and the run header (a
// started one) print what runs.
#include <gtest/gtest.h>

#include "tests/lagrangian/scene_runs.h"

namespace parallax::lagrangian {
namespace {

using testing::case_file;

const Term* find_term(const std::vector<Term>& terms, const std::string& name) {
  for (const auto& t : terms) {
    if (t.name == name) return &t;
  }
  return nullptr;
}

void expect_same_terms(const std::vector<Term>& a, const std::vector<Term>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].detail, b[i].detail);
  }
}

TEST(LagrangianTerms, AreReadFromTheBuiltDynamics) {
  const Scene tg = load_scene_file(case_file("taylor-green-2d"));
  const auto printed = parallax::make_solver("lagrangian")->terms(tg);
  auto started = parallax::make_solver("lagrangian");
  started->start(tg, tg.level("lagrangian", 0));
  expect_same_terms(printed, started->terms(tg));
  ASSERT_NE(find_term(printed, "incompressibility J = J0"), nullptr);
  EXPECT_NE(find_term(printed, "incompressibility J = J0")->detail.find("LU"), std::string::npos);
  EXPECT_NE(find_term(printed, "viscous (Gerber)"), nullptr);
  EXPECT_EQ(find_term(printed, "gravity"), nullptr);
  EXPECT_EQ(find_term(printed, "free surface"), nullptr);

  // The option changes the solver built, and the line printed with it.
  const Scene cg =
      load_scene_file(case_file("taylor-green-2d"), {"solvers.lagrangian.pressure_solver=cg"});
  const auto iterative = parallax::make_solver("lagrangian")->terms(cg);
  ASSERT_NE(find_term(iterative, "incompressibility J = J0"), nullptr);
  EXPECT_NE(find_term(iterative, "incompressibility J = J0")->detail.find("CG + GAMG"),
            std::string::npos);

  const Scene wave =
      load_scene_file(case_file("gerstner-deep-period"), {"solvers.lagrangian.scheme=q2"});
  const auto waves = parallax::make_solver("lagrangian")->terms(wave);
  EXPECT_NE(find_term(waves, "gravity"), nullptr);
  EXPECT_NE(find_term(waves, "free surface"), nullptr);
  EXPECT_NE(find_term(waves, "bottom label line"), nullptr);
  EXPECT_EQ(find_term(waves, "viscous (Gerber)"), nullptr);
}

// Scheme spectral: its grid says which rows and products it was built with.
TEST(LagrangianTerms, SpectralSchemeDescribesItsGrid) {
  const Scene wave = load_scene_file(case_file("gerstner-deep"));
  const auto printed = parallax::make_solver("lagrangian")->terms(wave);
  auto started = parallax::make_solver("lagrangian");
  started->start(wave, wave.level("lagrangian", 0));
  expect_same_terms(printed, started->terms(wave));
  ASSERT_NE(find_term(printed, "label dynamics"), nullptr);
  EXPECT_NE(find_term(printed, "label dynamics")->detail.find("Fourier"), std::string::npos);
  const Scene rows =
      load_scene_file(case_file("gerstner-deep"),
                      {"solvers.lagrangian.rows=chebyshev", "solvers.lagrangian.dealias=false"});
  const auto chebyshev = parallax::make_solver("lagrangian")->terms(rows);
  ASSERT_NE(find_term(chebyshev, "label dynamics"), nullptr);
  const std::string detail = find_term(chebyshev, "label dynamics")->detail;
  EXPECT_NE(detail.find("Chebyshev–Gauss"), std::string::npos) << detail;
  EXPECT_NE(detail.find("at the nodes"), std::string::npos) << detail;
}

}  // namespace
}  // namespace parallax::lagrangian
