#include "bpm/core/command_line.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <deque>

namespace bpm {

struct CommandLine::Impl {
  CLI::App app;
  std::deque<Option> options;  // stable addresses for the handles given out
  Impl(const std::string& description, const std::string& name) : app(description, name) {}
};

CommandLine::Option* CommandLine::Option::required() {
  static_cast<CLI::Option*>(option_)->required();
  return this;
}

CommandLine::CommandLine(const std::string& description, const std::string& name)
    : impl_(std::make_unique<Impl>(description, name)), name_(name) {}

CommandLine::~CommandLine() = default;

CommandLine::Option* CommandLine::add_option(const std::string& name, std::string& target,
                                             const std::string& help) {
  Option& o = impl_->options.emplace_back();
  o.option_ = impl_->app.add_option(name, target, help);
  return &o;
}

void CommandLine::add_params_option(std::string& target, const std::string& help) {
  add_option("--params", target, help)->required();
  params_file_ = &target;
}

const std::string& CommandLine::params_file() const {
  static const std::string none;
  return params_file_ ? *params_file_ : none;
}

void CommandLine::add_flag(const std::string& name, bool& target, const std::string& help) {
  impl_->app.add_flag(name, target, help);
}

int CommandLine::parse(int argc, char** argv) {
  try {
    impl_->app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return impl_->app.exit(e);
  } catch (const CLI::ParseError& e) {  // bad command line: one line, exit 2
    std::fprintf(stderr, "%s: error: %s (see --help)\n", name_.c_str(), e.what());
    return 2;
  }
  return -1;
}

}  // namespace bpm
