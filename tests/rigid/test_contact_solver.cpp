// The rigid step's Gauss–Seidel sweeps on their own, against a chain with an exact answer.
#include <catch2/catch.hpp>

#include "packers/rigid/contact_solver.hpp"

using namespace packbed;
using packbed::rigid::ContactSolver;
using packbed::rigid::SolverContact;
using packbed::rigid::SweepGroups;

namespace {

// A frictionless, perfectly inelastic row between slots a and b, b to the right of a.
SolverContact touching_row(int a, int b, double inv_mass) {
  SolverContact c;
  c.a = a;
  c.b = b;
  c.n = Vec3(-1, 0, 0);
  c.inv_mass_a = c.inv_mass_b = inv_mass;
  c.mass_n = 1.0 / (2 * inv_mass);
  c.mass_t = c.mass_n;
  c.mu = 0.0;
  c.target = 0.0;
  return c;
}

}  // namespace

// Three equal spheres touching in a row, the left one moving right at v: a plastic impact leaves all
// three at v/3. The row between the two resting spheres comes first and is open in the first sweep;
// it closes only after the row behind it has moved the middle sphere, later in the same sweep. A
// sweep that skipped open rows whose spheres had not changed would leave the right sphere at rest.
TEST_CASE("rigid solver: an open row closes once a later row of the same sweep moves its sphere", "[physics]") {
  const double v = 0.8, inv_mass = 2.0;
  ContactSolver solver;
  solver.set_bodies(3);
  solver.set_body(0, Vec3(v, 0, 0), Vec3::Zero());
  solver.set_body(1, Vec3::Zero(), Vec3::Zero());
  solver.set_body(2, Vec3::Zero(), Vec3::Zero());
  solver.contacts() = {touching_row(1, 2, inv_mass), touching_row(0, 1, inv_mass)};
  // One group holding both rows.
  const SweepGroups groups{{0, 2}, {0, 1}};
  bool converged = false;
  const int sweeps = solver.solve(groups, 500, 1e-14, 1, converged);
  REQUIRE(converged);
  CHECK(sweeps > 2);
  Vec3 momentum = Vec3::Zero();
  for (int slot = 0; slot < 3; ++slot) {
    const Vec3 u = (slot == 0 ? Vec3(v, 0, 0) : Vec3::Zero()) + solver.velocity_change(slot);
    CHECK(u.x() == Approx(v / 3).epsilon(1e-9));
    momentum += u;
  }
  CHECK(momentum.x() == Approx(v).epsilon(1e-12));
  // The impulses carry the two spheres ahead of each row: 2/3 and 1/3 of m v.
  CHECK(solver.contacts()[1].lambda_n == Approx(2.0 / 3.0 * v / inv_mass).epsilon(1e-9));
  CHECK(solver.contacts()[0].lambda_n == Approx(1.0 / 3.0 * v / inv_mass).epsilon(1e-9));
}

// Two rows that never close (spheres drifting apart) are evaluated once and stay untouched: the
// sweeps converge at once and change no velocity.
TEST_CASE("rigid solver: rows that stay open change nothing and converge in one sweep", "[physics]") {
  ContactSolver solver;
  solver.set_bodies(3);
  solver.set_body(0, Vec3(-0.3, 0, 0), Vec3::Zero());
  solver.set_body(1, Vec3::Zero(), Vec3(0, 0, 5));
  solver.set_body(2, Vec3(0.4, 0, 0), Vec3::Zero());
  solver.contacts() = {touching_row(0, 1, 1.0), touching_row(1, 2, 1.0)};
  bool converged = false;
  CHECK(solver.solve(SweepGroups{{0, 2}, {0, 1}}, 50, 1e-14, 1, converged) == 1);
  CHECK(converged);
  for (int slot = 0; slot < 3; ++slot) {
    CHECK(solver.velocity_change(slot).isZero(0));
    CHECK(solver.spin_change(slot).isZero(0));
  }
}

// The world reloads the rows in place every step (ContactSolver::contacts() keeps its storage), so
// what a row remembers of its last visit must not outlive its solve. Here the second solve reuses
// the first one's rows: the row between the two right spheres, left open in the first solve, must
// close in the second, where the middle sphere runs into the right one.
TEST_CASE("rigid solver: a row reloaded in place for the next step forgets its last visit", "[physics]") {
  ContactSolver solver;
  const SweepGroups groups{{0, 2}, {0, 1}};
  bool converged = false;
  solver.set_bodies(3);
  solver.set_body(0, Vec3(4.0, 0, 0), Vec3::Zero());
  solver.set_body(1, Vec3::Zero(), Vec3::Zero());
  solver.set_body(2, Vec3(4.0, 0, 0), Vec3::Zero());
  solver.contacts() = {touching_row(0, 1, 1.0), touching_row(1, 2, 1.0)};
  solver.solve(groups, 200, 1e-14, 1, converged);
  REQUIRE(converged);
  REQUIRE(solver.velocity_change(2).isZero(0));  // the right sphere ran ahead: its row stayed open

  solver.set_bodies(3);
  solver.set_body(1, Vec3(1.0, 0, 0), Vec3::Zero());
  for (SolverContact& c : solver.contacts()) {
    c.lambda_n = 0;
    c.lambda_t.setZero();
  }
  solver.solve(groups, 200, 1e-14, 1, converged);
  REQUIRE(converged);
  CHECK(solver.velocity_change(0).isZero(0));
  CHECK(solver.velocity_change(1).x() == Approx(-0.5).epsilon(1e-9));
  CHECK(solver.velocity_change(2).x() == Approx(0.5).epsilon(1e-9));
}
