#include "core/cli.hpp"

#include <omp.h>

#include <iostream>

#include "core/types.hpp"

namespace anisogran {

void add_common_options(CLI::App& app, CommonOptions& options, int needs) {
  if (needs & static_cast<int>(Needs::in))
    app.add_option("--in", options.in, "input packing-state file (HDF5)")->required();
  if (needs & static_cast<int>(Needs::out))
    app.add_option("--out", options.out, "output file, written atomically")->required();
  if (needs & static_cast<int>(Needs::scene))
    app.add_option("--scene", options.scene,
                   "scene YAML (contact law and effects); default: the scene stored in --in");
  if (needs & static_cast<int>(Needs::seed))
    app.add_option("--seed", options.seed, "random seed")->capture_default_str();
  app.add_option("--threads", options.threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--quiet", options.quiet, "print nothing but errors");
}

int run_tool_main(CLI::App& app, int argc, char** argv, const std::function<void()>& body) {
  const std::string tool = app.get_name();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": error: " << e.what() << " (see " << tool << " --help)\n";
    return 2;
  }
  try {
    if (auto* threads = app.get_option_no_throw("--threads"); threads && threads->as<int>() > 0)
      omp_set_num_threads(threads->as<int>());
    body();
    return 0;
  } catch (const Error& e) {
    std::cerr << tool << ": error: " << e.what() << "\n";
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
