// The executables' command line: named string options and flags with their
// help, parsed by CLI11. Only command_line.cpp includes CLI11, whose
// templates took most of each executable's compile time (docs/build.md).
#pragma once
#include <memory>
#include <string>

namespace bpm {

class CommandLine {
 public:
  // One option, to mark required (as CLI11's Option::required).
  class Option {
   public:
    Option* required();

   private:
    friend class CommandLine;
    void* option_ = nullptr;  // the CLI::Option
  };

  CommandLine(const std::string& description, const std::string& name);
  ~CommandLine();
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  Option* add_option(const std::string& name, std::string& target, const std::string& help);
  // The required "--params" option: the parameters file, whose path a
  // ParamError's line starts with (app_main.hpp).
  void add_params_option(std::string& target, const std::string& help);
  void add_flag(const std::string& name, bool& target, const std::string& help);
  const std::string& name() const { return name_; }
  // The path given to add_params_option's option, empty if none.
  const std::string& params_file() const;

  // Parses argv into the targets. Returns -1 to go on, or the exit code to
  // leave with: 0 after --help (printed), 2 after a bad command line (one
  // line on stderr naming the problem).
  int parse(int argc, char** argv);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string name_;
  const std::string* params_file_ = nullptr;  // add_params_option's target
};

}  // namespace bpm
