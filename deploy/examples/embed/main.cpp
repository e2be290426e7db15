// vehicle-main YARD VEHICLE [TRANSPORT [PROFILE [DOMAIN]]]: a vehicle's own main loop with its
// yardmesh agent embedded; YARD_POLICY_FILE names the run's policy file, as for yard-agent.
// The loop does the vehicle's work; each time the agent decides a tick, the loop reads where
// the vehicle should be and would drive there.
#include <cstdlib>
#include <iostream>
#include <string>

#include "yard/agent/embedded_vehicle.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: vehicle-main YARD VEHICLE [TRANSPORT [PROFILE [DOMAIN]]]\n";
    return 2;
  }
  try {
    yard::agent::EmbeddedVehicle::Options options;
    options.yard_file = argv[1];
    options.vehicle = static_cast<yard::core::VehicleId>(std::stoul(argv[2]));
    if (argc > 3) options.transport = argv[3];
    if (argc > 4) options.profile = argv[4];
    if (argc > 5) options.domain = std::stoi(argv[5]);
    if (const char* policy_file = std::getenv("YARD_POLICY_FILE")) options.policy_file = policy_file;
    yard::agent::EmbeddedVehicle agent(options);
    std::cerr << "vehicle " << options.vehicle << ": " << agent.describe() << "\n";
    agent.join(std::chrono::seconds(60));
    auto last_status = yard::core::VehicleStatus::waiting_outside;
    bool arrived = false;
    while (!agent.finished()) {
      // ... the vehicle's own work: sensors, drive control, health ...
      if (agent.poll()) {
        const auto state = agent.state();
        if (state && (!arrived || state->status != last_status)) {
          arrived = true;
          last_status = state->status;
          std::cout << "tick " << state->tick << ": " << yard::core::to_string(state->status) << " at ["
                    << state->cell.x << ", " << state->cell.y << "]\n";
        }
      }
      agent.wait(std::chrono::milliseconds(5));
    }
    std::cout << "run over\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vehicle-main: " << e.what() << "\n";
    return 1;
  }
}
