// `crazysim firmware params` and `crazysim firmware logs`: the simulated firmware's
// param and log tables, one entry a line, in TOC order, read from a booted drone.
//   params: group.name<TAB>type<TAB>default
//   logs:   group.name<TAB>type
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "firmware/crazyflie.h"
#include "firmware/registry.h"
#include "firmware/stack.h"
#include "runtime/cli/commands.h"

namespace crazysim::cli {

namespace {

// Integers print as integers, floats in their shortest round-trip form.
std::string format_default(fw::VarType type, double v) {
  if (type == fw::VarType::Float) return fmt::format("{}", static_cast<float>(v));
  return fmt::format("{}", static_cast<long long>(v));
}

int print_params(bool flow_deck) {
  fw::PlatformConfig config;
  config.flow_deck = flow_deck;
  fw::Crazyflie cf(config);
  for (const auto& p : cf.stack().registry.params()) {
    std::string line = fmt::format("{}.{}\t{}\t{}\n", p.group, p.name, fw::var_type_name(p.type),
                                   format_default(p.type, p.default_value));
    std::fputs(line.c_str(), stdout);
  }
  return 0;
}

int print_logs() {
  fw::Crazyflie cf(fw::PlatformConfig{});
  for (const auto& l : cf.stack().registry.logs()) {
    std::string line = fmt::format("{}.{}\t{}\n", l.group, l.name, fw::var_type_name(l.type));
    std::fputs(line.c_str(), stdout);
  }
  return 0;
}

}  // namespace

void add_firmware_command(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("firmware", "Inspect the simulated Crazyflie firmware");
  cmd->require_subcommand(1);
  auto* params = cmd->add_subcommand(
      "params", "List every param: group.name<TAB>type<TAB>default, in TOC order");
  // The flag's storage must outlive parsing: the callback owns it.
  auto flow_deck = std::make_shared<bool>(false);
  params->add_flag("--flow-deck", *flow_deck,
                   "Boot with a flow deck (changes deck.* and the automatic estimator choice)");
  params->callback([&run, flow_deck] { run = [flow_deck] { return print_params(*flow_deck); }; });
  auto* logs =
      cmd->add_subcommand("logs", "List every log variable: group.name<TAB>type, in TOC order");
  logs->callback([&run] { run = [] { return print_logs(); }; });
}

}  // namespace crazysim::cli
