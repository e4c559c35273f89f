#include "command.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "hnav/core/error.hpp"

#ifdef HNAV_HAVE_VIZ
#include "hnav/viz/progress_bar.hpp"
#endif

namespace hnav::cli {

CLI::App* CommandRegistry::addVerb(CLI::App& parent, const std::string& name, const std::string& description,
                                   const std::string& example, std::function<int()> action) {
  CLI::App* verb = parent.add_subcommand(name, description);
  verb->footer("Example:\n  " + example);
  verbs_.push_back({verb, std::move(action)});
  return verb;
}

void CommandRegistry::addCommonOptions(CLI::App* verb, CommonOptions& options, bool out, bool seed) {
  if (out) verb->add_option("--out", options.out, "Output directory (created if missing)");
  if (seed) verb->add_option("--seed", options.seed, "Seed of every random choice (same seed, same result)");
  verb->add_flag("--json", options.json, "Print the result as one JSON object on stdout");
  verb->add_flag("--quiet", options.quiet, "No progress bar and no human summary");
}

int CommandRegistry::runParsed() const {
  for (const Verb& verb : verbs_) {
    if (verb.app->parsed()) return verb.action();
  }
  return -1;
}

CLI::Validator numberIn(double lo, double hi, bool lo_open) {
  std::ostringstream range;
  range << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
  auto check = [lo, hi, lo_open](std::string& text) -> std::string {
    const char* begin = text.c_str();
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0') return {};  // not a number: CLI11's conversion reports the usage error
    std::string why;
    return checkRange(v, lo, hi, "the value", &why, lo_open) ? std::string() : why;
  };
  return CLI::Validator(check, "NUMBER in " + range.str(), "numberIn");
}

std::unique_ptr<Progress> makeProgress(const CommonOptions& options) {
#ifdef HNAV_HAVE_VIZ
  if (options.quiet || options.json || !isTerminal(stderr)) return std::make_unique<SilentProgress>();
  return std::make_unique<TerminalProgressBar>(stderr);
#else
  (void)options;  // no bar without hnav::viz
  return std::make_unique<SilentProgress>();
#endif
}

void printJson(const nlohmann::json& document) { std::cout << document.dump() << std::endl; }

}  // namespace hnav::cli
