// Shared entry point of the executables: one-line errors and exit codes.
//   0 success, 1 internal error, 2 bad input, 3 the simulation had to stop.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "bpm/params.hpp"
#include "bpm/stepper.hpp"

namespace bpm {

template <class Body>
int app_main(CLI::App& app, int argc, char** argv, Body&& body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // bad command line: one line, exit 2
    std::fprintf(stderr, "%s: error: %s (see --help)\n", app.get_name().c_str(), e.what());
    return 2;
  }
  try {
    body();
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", app.get_name().c_str(), e.what());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "%s: stopped: %s\n", app.get_name().c_str(), e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", app.get_name().c_str(), e.what());
    return 1;
  }
}

}  // namespace bpm
