#include "app/cli.hpp"

#include <omp.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <iostream>
#include <limits>

#include "core/atomic_file.hpp"

namespace anisogran {

namespace {

bool read_number(const std::string& word, double& value) {
  return CLI::detail::lexical_cast(word, value);
}

// CLI11's type names (CLI::detail::type_name): "FLOAT" for floating-point options (and their
// vectors), "UINT" for unsigned integers.
const CLI::Validator& finite_number() {
  static const CLI::Validator validator(
      [](std::string& word) -> std::string {
        double value = 0;
        if (read_number(word, value) && !std::isfinite(value))
          return "expected a finite number, got '" + word + "'";
        return {};
      },
      "", "FINITE");
  return validator;
}

// "expected a whole number between MIN and MAX" where the word, from its first digit or sign,
// does not fit Integer (CLI11 would clamp it to the limit silently); empty otherwise.
template <typename Integer>
std::string out_of_range(const std::string& word, std::size_t first) {
  Integer value = 0;
  const char* begin = word.data() + first + (word[first] == '+' ? 1 : 0);
  if (std::from_chars(begin, word.data() + word.size(), value).ec != std::errc::result_out_of_range)
    return {};
  return "expected a whole number between " + std::to_string(std::numeric_limits<Integer>::min()) +
         " and " + std::to_string(std::numeric_limits<Integer>::max()) + ", got '" + word + "'";
}

// A minus sign (CLI11 would wrap -5 to 2^64 - 5) and a number past 2^64 - 1 are refused, echoing
// the word as typed.
const CLI::Validator& unsigned_integer() {
  static const CLI::Validator validator(
      [](std::string& word) -> std::string {
        const auto first = word.find_first_not_of(" \t");
        if (first == std::string::npos) return {};
        if (word[first] == '-') return "expected a whole number >= 0, got '" + word + "'";
        return out_of_range<unsigned long long>(word, first);
      },
      "", "UNSIGNED");
  return validator;
}

// A signed whole number past the range of a 64-bit integer (narrower types, such as --threads,
// CLI11 checks itself).
const CLI::Validator& signed_integer() {
  static const CLI::Validator validator(
      [](std::string& word) -> std::string {
        const auto first = word.find_first_not_of(" \t");
        return first == std::string::npos ? std::string() : out_of_range<long long>(word, first);
      },
      "", "INTEGER");
  return validator;
}

// A floating-point check: a non-finite word is "expected a finite number", one that accept()
// refuses "expected <expected>", each echoing the word.
CLI::Validator number_check(bool (*accept)(double), const std::string& expected,
                            const std::string& name) {
  return CLI::Validator(
      [accept, expected](std::string& word) -> std::string {
        double value = 0;
        const bool number = read_number(word, value);
        if (number && !std::isfinite(value)) return "expected a finite number, got '" + word + "'";
        if (!number || !accept(value)) return "expected " + expected + ", got '" + word + "'";
        return {};
      },
      name, name);
}

// A library message may start with "<tool>: " ("shear: turning point 2 repeats ..."), also after
// the input file the tool put in front ("in.h5: shear: ..."): both would name the tool twice.
std::string without_tool_prefix(std::string message, const std::string& tool) {
  const std::string prefix = tool + ": ";
  if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
  const std::string inner = ": " + prefix;
  for (auto at = message.find(inner); at != std::string::npos; at = message.find(inner, at + 2))
    message.erase(at + 2, prefix.size());
  return message;
}

}  // namespace

const CLI::Validator& positive_number() {
  static const CLI::Validator validator =
      number_check([](double x) { return x > 0; }, "a number > 0", "POSITIVE");
  return validator;
}

const CLI::Validator& non_negative_number() {
  static const CLI::Validator validator =
      number_check([](double x) { return x >= 0; }, "a number >= 0", "NONNEGATIVE");
  return validator;
}

const CLI::Validator& open_unit_interval() {
  static const CLI::Validator validator = number_check(
      [](double x) { return x > 0 && x < 1; }, "a number between 0 and 1 (exclusive)", "FRACTION");
  return validator;
}

namespace {

// An empty word (--out "$UNSET") is no file name; the output plan would take it for an option
// not given.
const CLI::Validator& file_name() {
  static const CLI::Validator validator(
      [](std::string& word) -> std::string {
        return word.empty() ? "expected a file name, got ''" : std::string();
      },
      "");
  return validator;
}

}  // namespace

void add_common_options(CLI::App& app, CommonOptions& options, int needs) {
  if (needs & static_cast<int>(Needs::in))
    app.add_option("--in", options.in, "input packing-state file (HDF5)")
        ->required()
        ->check(file_name());
  if (needs & static_cast<int>(Needs::out))
    app.add_option("--out", options.out, "output file, written atomically")
        ->required()
        ->check(file_name());
  if (needs & static_cast<int>(Needs::scene))
    app.add_option("--scene", options.scene,
                   "scene YAML (contact law and effects); default: the scene stored in --in");
  if (needs & static_cast<int>(Needs::seed))
    app.add_option("--seed", options.seed, "random seed")->capture_default_str();
  app.add_option("--threads", options.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")
      ->check(non_negative_number())
      ->capture_default_str();
  app.add_flag("--quiet", options.quiet, "print nothing but errors");
}

int run_tool_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  const std::string tool = app.get_name();
  for (CLI::Option* option : app.get_options()) {
    const std::string type = option->get_type_name();  // "FLOAT", "FLOAT:POSITIVE", ...
    const std::string base = type.substr(0, type.find(':'));
    if (base == "FLOAT") option->check(finite_number());
    if (base == "UINT") option->check(unsigned_integer());
    if (base == "INT") option->check(signed_integer());
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": error: " << without_tool_prefix(e.what(), tool) << " (see " << tool
              << " --help)\n";
    return 2;
  }
  try {
    if (auto* threads = app.get_option_no_throw("--threads"); threads && threads->as<int>() > 0)
      omp_set_num_threads(threads->as<int>());
    // All or nothing (core/atomic_file.hpp): the outputs are renamed into place only when the
    // whole run has succeeded; a failure removes them, an interruption keeps what a resume needs.
    OutputGroup outputs;
    try {
      body();
      outputs.commit();
    } catch (const Interrupted&) {
      throw;
    } catch (...) {
      outputs.discard();
      throw;
    }
    return 0;
  } catch (const UsageError& e) {
    std::cerr << tool << ": error: " << without_tool_prefix(e.what(), tool) << " (see " << tool
              << " --help)\n";
    return 2;
  } catch (const Interrupted& e) {
    std::cerr << tool << ": " << without_tool_prefix(e.what(), tool) << "\n";
    return kInterruptedExitCode;
  } catch (const Error& e) {
    std::cerr << tool << ": error: " << without_tool_prefix(e.what(), tool) << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << tool << ": error: unexpected failure: " << e.what() << "\n";
    return 1;
  }
}

void info(const CommonOptions& options, const std::string& message) {
  if (!options.quiet) std::cerr << message << "\n";
}

}  // namespace anisogran
