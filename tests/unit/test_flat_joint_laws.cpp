// The flat joint's exact prestress (install_uniaxial_prestress,
// docs/flat_joint.md) is solved for the first branches of two laws only:
// linear_bonded (the rock) and joint_bilinear (the joint). A column whose
// rock contacts carry any other law must be refused with that law's name,
// not computed with the wrong stiffness or stopped by a bad variant access.
// (The two laws it supports are checked against the closed form in
// test_flat_joint.cpp.)
#include <gtest/gtest.h>

#include <string>

#include "bpm/build/flat_joint.hpp"
#include "bpm/core/params.hpp"
#include "physics_helpers.hpp"

namespace {

constexpr double kR = 0.665e-3, kKn = 6.2e10, kKs = 2.48e10;  // m, N/m

bpm::LatticeParams column() {  // 10 balls wide, 40 rows (an even count, flat_joint.hpp)
  const double row = 1.7320508075688772 * kR;
  return {"hexagonal", 20 * kR, 2 * kR + (40 - 0.75) * row, kR, 2977.0,
          {kKn, kKs, 0.5, bpm::test::kUnbreakable, bpm::test::kUnbreakable}, 0.5 * kR};
}

}  // namespace

TEST(FlatJointLaws, AnotherLawIsRefusedByName) {
  bpm::Model m = bpm::build_mirror_column(column());
  // the same stiffnesses, as a parallel bond without bond springs
  m.laws.at(0) = bpm::ParallelBondLaw{{kKn, kKs, 0.5, 0.0, 0.0, 1.0, 1e300, 1e300}};
  try {
    bpm::install_uniaxial_prestress(m, 1e6);
    FAIL() << "a parallel-bond column was prestressed";
  } catch (const bpm::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("parallel_bond"), std::string::npos) << e.what();
  }
}
