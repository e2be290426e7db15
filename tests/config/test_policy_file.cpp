#include <catch2/catch.hpp>

#include "../support/test_yards.hpp"
#include "yard/config/policy_file.hpp"
#include "yard/sim/run.hpp"

using namespace yard;
using Catch::Matchers::Contains;

namespace {

std::string policy_file_error(const std::string& text) {
  try {
    (void)config::load_policy_text(text, "policy.yaml");
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a policy file sets the weights of equation (1) and the planning bounds", "[config][policy]") {
  const auto p = config::load_policy_text(R"(# tuned for a yard with slow chargers
priority:
  battery: 90
  trust: 0
planning:
  horizon: 200
  wait_slack: 32
)",
                                          "policy.yaml");
  CHECK(p.weights.battery == 90);
  CHECK(p.weights.completed == 20);  // left out: the paper's
  CHECK(p.weights.overtime == 5);
  CHECK(p.weights.trust == 0);
  CHECK(p.horizon == 200);
  CHECK(p.wait_slack == 32);
  CHECK(config::describe(p) == "priority 90/20/5/0, horizon 200, wait slack 32");

  SECTION("an empty file is the paper's parameters, with their digest") {
    const auto paper = config::load_policy_text("", "empty.yaml");
    CHECK(core::parameters_hash(paper) == core::parameters_hash(core::OrchestratedConfig{}));
    CHECK(core::parameters_hash(p) != core::parameters_hash(paper));
  }
}

TEST_CASE("a policy file sets the adaptive gate's admission limits", "[config][policy]") {
  const auto p = config::load_policy_text("admission:\n  max_in_yard: 30\n  parking_reserve: 2\n", "gate.yaml");
  CHECK(p.admission.max_in_yard == 30);
  CHECK(p.admission.parking_reserve == 2);
  CHECK(config::describe(p) ==
        "priority 60/20/5/1, horizon 250, wait slack 64, at most 30 in the yard, 2 parking bays kept free");
  CHECK(core::parameters_hash(p) != core::parameters_hash(core::OrchestratedConfig{}));
  // Limits at 0 are the gate without limits: the digest of the file without the key.
  const auto off = config::load_policy_text("admission:\n  max_in_yard: 0\n", "off.yaml");
  CHECK(core::parameters_hash(off) == core::parameters_hash(core::OrchestratedConfig{}));
  CHECK_NOTHROW(config::check_parameters_apply(core::PolicyKind::adaptive, p, "gate.yaml"));
  CHECK_NOTHROW(config::check_parameters_apply(core::PolicyKind::orchestrated, off, "off.yaml"));
  try {
    config::check_parameters_apply(core::PolicyKind::orchestrated, p, "gate.yaml");
    FAIL("no error");
  } catch (const config::ConfigError& e) {
    CHECK_THAT(e.what(), Contains("gate.yaml: admission: limits act on the adaptive policy's gate only; policy "
                                  "orchestrated has none"));
  }
}

TEST_CASE("a bad policy file is refused with file, line and key", "[config][policy]") {
  CHECK_THAT(policy_file_error("priority:\n  battery: 60\n  speed: 3\n"),
             Contains("policy.yaml:3: priority.speed: unknown key (known: battery, completed, overtime, trust)"));
  CHECK_THAT(policy_file_error("planning:\n  horizon: soon\n"), Contains("policy.yaml:2: planning.horizon: expected"));
  CHECK_THAT(policy_file_error("priority:\n  trust: -1\n"),
             Contains("policy.yaml:2: priority.trust: must be in [0, 1000000]"));
  CHECK_THAT(policy_file_error("planning:\n  horizon: 300\n"), Contains("planning.horizon: must be in [1, 255] ticks"));
  CHECK_THAT(policy_file_error("planning:\n  horizon: 100\n  wait_slack: 101\n"),
             Contains("policy.yaml:3: planning.wait_slack: must be in [0, horizon] (100)"));
  CHECK_THAT(policy_file_error("weights: {}\n"),
             Contains("policy.yaml:1: weights: unknown key (known: admission, planning, priority)"));
  CHECK_THAT(policy_file_error("admission:\n  max_in_yard: -3\n"),
             Contains("policy.yaml:2: admission.max_in_yard: must be in [0, 1000000]"));
  CHECK_THAT(policy_file_error("admission:\n  reserve: 3\n"),
             Contains("policy.yaml:2: admission.reserve: unknown key (known: max_in_yard, parking_reserve)"));
  CHECK_THAT(policy_file_error("admission: 5\n"), Contains("policy.yaml:1: admission: expected a mapping"));
  CHECK_THAT(policy_file_error("- 1\n- 2\n"), Contains("policy.yaml:1: (document)"));
  CHECK_THAT(policy_file_error("priority: [1, 2\n"), Contains("policy.yaml:"));
  try {
    (void)config::load_policy_file("/nonexistent/policy.yaml");
    FAIL("no error");
  } catch (const config::ConfigError& e) {
    CHECK_THAT(e.what(), Contains("/nonexistent/policy.yaml:0: (file): cannot open the policy file"));
  }
}

TEST_CASE("the policy parameters change the plan and are stated in the run's summary", "[config][policy]") {
  const auto yard = test::preset("small");
  sim::RunOptions paper;
  paper.world.demand = 80;
  paper.world.seed = 3;
  sim::RunOptions tuned = paper;
  tuned.orchestrated = config::load_policy_text("priority:\n  battery: 0\n  completed: 0\n  trust: 10\n", "p.yaml");
  std::ostringstream a;
  std::ostringstream b;
  paper.trace = &a;
  tuned.trace = &b;
  const auto with_paper = sim::run_in_process(yard, paper);
  const auto with_tuned = sim::run_in_process(yard, tuned);
  CHECK(with_paper.policy_hash == core::parameters_hash(core::OrchestratedConfig{}));
  CHECK(with_tuned.policy_hash == core::parameters_hash(tuned.orchestrated));
  CHECK(a.str() != b.str());
}
