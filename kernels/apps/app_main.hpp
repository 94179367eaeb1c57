// Shared entry point of the executables: one-line errors and exit codes.
//   0 success, 1 internal error, 2 bad input, 3 the simulation had to stop.
// A bad parameter (ParamError) is printed after the --params file's path, so
// the line names the file, the key, the value and the allowed range.
#pragma once
#include <cstdio>
#include <string>
#include <exception>

#include "bpm/core/command_line.hpp"
#include "bpm/core/params.hpp"
#include "bpm/core/stepper.hpp"

namespace bpm {

template <class Body>
int app_main(CommandLine& app, int argc, char** argv, Body&& body) {
  if (const int code = app.parse(argc, argv); code >= 0) return code;
  try {
    body();
    return 0;
  } catch (const ParamError& e) {  // a value of the parameters file: name the file
    const std::string& file = app.params_file();
    std::fprintf(stderr, "%s: error: %s%s%s\n", app.name().c_str(), file.c_str(),
                 file.empty() ? "" : ": ", e.what());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: error: %s\n", app.name().c_str(), e.what());
    return 2;
  } catch (const SimulationError& e) {
    std::fprintf(stderr, "%s: stopped: %s\n", app.name().c_str(), e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: internal error: %s\n", app.name().c_str(), e.what());
    return 1;
  }
}

}  // namespace bpm
