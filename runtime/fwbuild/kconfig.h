// A small Kconfig evaluator: the part of the language crazyflie-firmware's Kconfig files
// use (bool/tristate/int/hex/string, prompt, default, def_bool, depends on, select, range,
// if/endif, menu/endmenu with depends on / visible if, choice/endchoice, source,
// mainmenu, comment, help), resolved as the Linux kconfig tool (`conf`) resolves a
// defconfig: a user value counts only while its symbol is visible, otherwise the first
// default whose condition holds; `select` forces a bool on; a choice takes the user's
// member if visible, else its first applicable default, else its first visible member.
// Tristate is read as bool (m is y): the firmware has no modules.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace crazysim::rt::fwbuild {

class Kconfig {
 public:
  Kconfig();
  ~Kconfig();
  Kconfig(Kconfig&&) noexcept;
  Kconfig& operator=(Kconfig&&) noexcept;

  // Parses `file` (relative to `root`, as `source` lines are). Errors go to errors() as
  // "path:line: message"; parsing goes on after one.
  void parse_file(const std::string& root, const std::string& file);
  // Parses text as if it were the file `name` (tests).
  void parse_text(const std::string& text, const std::string& name = "Kconfig");

  // A defconfig or .config: `CONFIG_X=value` and `# CONFIG_X is not set`. Later lines win.
  // Names the Kconfig does not define are kept in unknown().
  void read_config_text(const std::string& text, const std::string& name = "defconfig");
  // One `CONFIG_X=value` (or `X=value`) assignment, as a line of a defconfig.
  bool set_user_value(const std::string& assignment);

  // The resolved value of a symbol (without CONFIG_): "y"/"n" for bools, the number or the
  // text (unquoted) otherwise; "" when it has none. Undefined names give "".
  std::string value(const std::string& name);
  // Every symbol that the real tool writes, in definition order, as (name, value): the
  // bools that are y and the int/hex/string symbols that are visible or have a default.
  std::vector<std::pair<std::string, std::string>> resolved();
  // The text of include/generated/autoconf.h: `#define CONFIG_X 1` for y, numbers as they
  // are (hex with 0x), strings quoted.
  std::string autoconf_header();
  // Every `CONFIG_X=value` line of the resolved configuration (y-bools, numbers, strings),
  // for the Kbuild conditions and the build hash.
  std::map<std::string, std::string> config_map();

  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& unknown() const { return unknown_; }

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> errors_;
  std::vector<std::string> unknown_;
};

}  // namespace crazysim::rt::fwbuild
