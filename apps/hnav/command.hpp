#pragma once
// The thin CLI's plumbing: every verb (`hnav <system> <verb>`) is a CLI11 subcommand plus an action that runs
// after parsing. Verbs map flags one-to-one onto a library Options struct and call the library; nothing more.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hnav/core/progress.hpp"
#include "systems.hpp"

namespace hnav::cli {

/// Options every verb may take: --out, --seed, --json, --quiet.
struct CommonOptions {
  std::string out;          ///< output directory (created if missing); empty = write no files
  std::uint64_t seed = 1;   ///< seed of every random choice
  bool json = false;        ///< machine-readable result on stdout
  bool quiet = false;       ///< no progress bar, no human summary
};

/// Registry of verbs: the action of the one subcommand that was parsed runs after parsing.
class CommandRegistry {
 public:
  /// Adds `hnav <parent> <name>`; `example` is shown under --help. Returns the subcommand to add options to.
  CLI::App* addVerb(CLI::App& parent, const std::string& name, const std::string& description,
                    const std::string& example, std::function<int()> action);
  /// Adds --out/--seed/--json/--quiet (the ones asked for) to a verb, bound to `options`.
  static void addCommonOptions(CLI::App* verb, CommonOptions& options, bool out = true, bool seed = true);
  /// Runs the parsed verb's action; returns its exit code, or -1 when no verb was parsed.
  int runParsed() const;

 private:
  struct Verb {
    CLI::App* app;
    std::function<int()> action;
  };
  std::vector<Verb> verbs_;
};

/// A CLI11 check for a numeric flag: the value must be a finite number in [lo, hi] (open at lo when `lo_open`).
/// NaN, ±inf and values beyond the bounds fail with "--flag: …", which the CLI reports as bad input (exit 1);
/// text that is no number at all passes on to CLI11's conversion, a usage error (exit 2). CLI::Range and
/// CLI::PositiveNumber let NaN through, so every numeric flag uses this instead.
CLI::Validator numberIn(double lo, double hi, bool lo_open = false);
/// numberIn(0, hi, true): a finite number > 0 and ≤ hi.
inline CLI::Validator positiveUpTo(double hi) { return numberIn(0.0, hi, true); }

/// A progress reporter for a verb: a bar on stderr when it is a terminal and --quiet is off, else silent.
std::unique_ptr<Progress> makeProgress(const CommonOptions& options);

/// Prints one JSON document on stdout (compact, one line).
void printJson(const nlohmann::json& document);

}  // namespace hnav::cli
