// A small option parser for the bvhsim subcommands: `--name value` and `--flag` options,
// each declared once with its help text and default, so `--help` and the errors come from
// the same table. Unknown options and missing values are usage errors (exit 2).
#pragma once

#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "commands.h"

namespace bvhsim::cli {

struct UsageError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

class OptionParser {
  public:
    OptionParser(std::string command, std::string synopsis);

    // A `--name VALUE` option; `default_value` empty means "no default" (optional).
    OptionParser& value(std::string name, std::string metavar, std::string help,
                        std::string default_value = "");
    OptionParser& flag(std::string name, std::string help);
    /// `--old_name` as a deprecated spelling of the declared option `--name` (options are
    /// extended, never renamed: docs/conventions.md §4); its value is read as `name`'s, and
    /// giving both is a usage error.
    OptionParser& deprecated_alias(std::string old_name, const std::string& name);

    // Parses `args`; returns false when --help was given (the help text is then printed).
    bool parse(Args args);

    bool has(const std::string& name) const;
    /// Whether `name` was declared (shared option sets with optional members).
    bool declares(const std::string& name) const;
    std::string get(const std::string& name) const;  // the value or its default
    bool flag_set(const std::string& name) const { return has(name); }
    double get_double(const std::string& name) const;
    long long get_int(const std::string& name) const;
    /// get_int, and UsageError "--name must be in low..high" outside that range.
    long long get_int_in(const std::string& name, long long low, long long high) const;
    /// The comma-separated items of the value; UsageError "--name is empty" for no item and
    /// "--name has an empty item" for an empty one.
    std::vector<std::string> get_list(const std::string& name) const;

    std::string help() const;
    /// The declared options' names, in declaration order (registries check against it).
    std::vector<std::string> names() const;

  private:
    struct Spec {
        std::string name, metavar, help, default_value;
        bool is_flag = false;
        std::string alias_of = {};  ///< set: a deprecated spelling of that option
    };
    const Spec& spec(const std::string& name) const;

    std::string m_command, m_synopsis;
    std::vector<Spec> m_specs;
    std::map<std::string, std::string> m_values;
    std::map<std::string, std::string> m_spelling;  ///< option -> the name it was given as
};

/// Prints `report` as indented JSON with --json, else through `print_text`; the exit status 0.
template <typename Json, typename PrintText>
int print_report(const OptionParser& options, const Json& report, PrintText print_text) {
    if (options.flag_set("json"))
        std::cout << report.dump(2) << '\n';
    else
        print_text(report);
    return 0;
}

/// The items of a comma-separated list as written (every option list is split here).
std::vector<std::string> split_list(const std::string& text);

}  // namespace bvhsim::cli
