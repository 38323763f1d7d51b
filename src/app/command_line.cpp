#include "command_line.hpp"

#include "crossplan/core/error.hpp"
#include "crossplan/core/text.hpp"

namespace crossplan::app {
namespace {

std::string flag(const std::string& option) {
  return "--" + option;
}

}  // namespace

po::typed_value<std::string>* number(const std::string& option, double& target, double min,
                                     double max) {
  return po::value<std::string>()
      ->default_value(core::format_double(target))
      ->notifier([&target, option, min, max](const std::string& text) {
        target = core::parse_double(text, flag(option), min, max);
      });
}

po::typed_value<std::string>* number(const std::string& option, int& target, int min, int max) {
  return po::value<std::string>()
      ->default_value(std::to_string(target))
      ->notifier([&target, option, min, max](const std::string& text) {
        target = core::parse_int(text, flag(option), min, max);
      });
}

po::typed_value<std::string>* number(const std::string& option, std::uint64_t& target,
                                     std::uint64_t min, std::uint64_t max) {
  return po::value<std::string>()
      ->default_value(std::to_string(target))
      ->notifier([&target, option, min, max](const std::string& text) {
        target = core::parse_uint64(text, flag(option), min, max);
      });
}

po::typed_value<std::string>* given_number(const std::string& option, int& target, int min,
                                           int max) {
  return po::value<std::string>()->notifier([&target, option, min, max](const std::string& text) {
    target = core::parse_int(text, flag(option), min, max);
  });
}

po::typed_value<std::string>* optional_number(const std::string& option,
                                              std::optional<double>& target, double min,
                                              double max) {
  return po::value<std::string>()->notifier([&target, option, min, max](const std::string& text) {
    target = core::parse_double(text, flag(option), min, max);
  });
}

po::typed_value<std::string>* optional_number(const std::string& option, std::optional<int>& target,
                                              int min, int max) {
  return po::value<std::string>()->notifier([&target, option, min, max](const std::string& text) {
    target = core::parse_int(text, flag(option), min, max);
  });
}

po::variables_map parse_command_line(const std::vector<std::string>& args,
                                     const po::options_description& options,
                                     std::vector<std::string>& positional,
                                     std::size_t max_positional) {
  std::vector<std::string> extra;
  po::options_description hidden;
  hidden.add_options()("positional-argument", po::value(&extra));
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description order;
  order.add("positional-argument", -1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(order).run(), vm);
  if (vm.count("help")) {
    return vm;
  }
  po::notify(vm);
  if (extra.size() > max_positional) {
    throw core::Error("unexpected argument '" + extra[max_positional] + "'" +
                      (max_positional == 0
                           ? " (this command takes options only)"
                           : " (only " + std::to_string(max_positional) + " positional argument" +
                                 (max_positional == 1 ? " is" : "s are") + " taken)"));
  }
  positional = extra;
  return vm;
}

po::variables_map parse_command_line(const std::vector<std::string>& args,
                                     const po::options_description& options,
                                     std::string* positional) {
  std::vector<std::string> given;
  po::variables_map vm = parse_command_line(args, options, given, positional != nullptr ? 1 : 0);
  if (positional != nullptr && !given.empty()) {
    *positional = given.front();
  }
  return vm;
}

}  // namespace crossplan::app
