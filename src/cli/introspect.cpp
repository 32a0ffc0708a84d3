#include "cli/introspect.hpp"

#include <algorithm>
#include <cctype>
#include <memory>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "core/representation.hpp"

namespace rotkit::cli {

const std::vector<std::string>& output_format_names() {
  static const std::vector<std::string> names = {"csv", "tsv", "ssv", "json", "jsonl", "text"};
  return names;
}

const std::vector<std::string>& input_format_names() {
  static const std::vector<std::string> names = {"auto", "csv",  "semicolon", "tsv",
                                                 "ssv",  "json", "jsonl"};
  return names;
}

const std::vector<std::string>& universal_modifiers() {
  static const std::vector<std::string> names = {"deg", "rad", "passive", "inv"};
  return names;
}

namespace {

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\t', ' ');
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s.empty() ? "-" : s;
}

std::vector<const CLI::App*> visible_subcommands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App* sub) { return !sub->get_group().empty(); });
}

void list_options(const CLI::App& app, const std::string& cmd, std::string& out) {
  for (const CLI::Option* opt : app.get_options()) {
    const std::string kind = value_kind(*opt);
    if (opt->nonpositional()) {
      const auto& s = opt->get_snames();
      const auto& l = opt->get_lnames();
      out += fmt::format("option\t{}\t{}\t{}\t{}\t{}\n", cmd, s.empty() ? "-" : "-" + s[0],
                         l.empty() ? "-" : "--" + l[0], kind, one_line(opt->get_description()));
    } else {
      const int n = opt->get_items_expected_max();
      out += fmt::format("positional\t{}\t{}\t{}\t{}\t{}\n", cmd, opt->get_name(), kind,
                         n >= 1000 ? std::string("*") : std::to_string(n),
                         one_line(opt->get_description()));
    }
  }
}

}  // namespace

std::string value_kind(const CLI::Option& opt) {
  if (opt.get_expected_max() == 0) return "flag";
  const std::string type = opt.get_type_name();
  const size_t brace = type.find(":{");
  if (brace != std::string::npos) {
    const size_t end = type.find('}', brace);
    std::string set = type.substr(brace + 2, end == std::string::npos ? end : end - brace - 2);
    set.erase(std::remove(set.begin(), set.end(), ' '), set.end());
    return "choice:" + set;
  }
  const std::string base = type.substr(0, type.find(':'));
  if (base == "REP") return "rep";
  if (base == "ROT") return "literal";
  if (base == "FILE") return "file";
  if (base == "CMD") return "command";
  const auto has_long = [&](const char* name) {
    const auto& l = opt.get_lnames();
    return std::find(l.begin(), l.end(), name) != l.end();
  };
  if (has_long("format")) return fmt::format("choice:{}", fmt::join(output_format_names(), ","));
  if (has_long("input-format"))
    return fmt::format("choice:{}", fmt::join(input_format_names(), ","));
  return "any";
}

std::string command_listing(const CLI::App& app) {
  std::string out;
  for (const CLI::App* sub : visible_subcommands(app))
    out += fmt::format("command\t{}\t{}\n", sub->get_name(), one_line(sub->get_description()));
  list_options(app, "-", out);
  for (const CLI::App* sub : visible_subcommands(app))
    list_options(*sub, sub->get_name(), out);
  out += fmt::format("values\trep\t{}\n", fmt::join(representation_spellings(), " "));
  out += fmt::format("values\tmodifier\t{}\n", fmt::join(universal_modifiers(), " "));
  out += fmt::format("values\tformat\t{}\n", fmt::join(output_format_names(), " "));
  out += fmt::format("values\tinput-format\t{}\n", fmt::join(input_format_names(), " "));
  return out;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : visible_subcommands(app))
    names.push_back(sub->get_name());
  return names;
}

std::string did_you_mean(std::string_view text, const std::vector<std::string>& candidates) {
  std::string best = nearest_spelling(text, candidates, 2);
  if (best.empty()) {
    // The start of exactly one candidate ("conv" for convert) is a suggestion too.
    size_t matches = 0;
    for (const auto& c : candidates)
      if (!text.empty() && c.starts_with(text)) ++matches, best = c;
    if (matches != 1) best.clear();
  }
  return best.empty() ? std::string() : fmt::format(" (did you mean {}?)", best);
}

/// An unknown option or subcommand in the arguments, said with a suggestion; empty if none.
static std::string unknown_name(const CLI::App& app, int argc, const char* const* argv) {
  const std::vector<std::string> names = subcommand_names(app);
  const auto long_names = [](const CLI::App& a) {
    std::vector<std::string> v;
    for (const CLI::Option* opt : a.get_options())
      for (const auto& l : opt->get_lnames())
        v.push_back("--" + l);
    for (const CLI::Option* opt :
         a.get_parent() ? a.get_parent()->get_options() : std::vector<const CLI::Option*>{})
      for (const auto& l : opt->get_lnames())
        v.push_back("--" + l);
    return v;
  };
  const CLI::App* sub = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    const bool number = arg.size() > 1 && arg[0] == '-' &&
                        (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
    if (arg.starts_with("--")) {
      const std::string name(arg.substr(0, arg.find('=')));
      const auto known = long_names(sub ? *sub : app);
      if (std::find(known.begin(), known.end(), name) != known.end()) continue;
      if (!sub) {
        for (const CLI::App* s : visible_subcommands(app)) {
          const auto theirs = long_names(*s);
          if (std::find(theirs.begin(), theirs.end(), name) != theirs.end())
            return fmt::format(
                "option '{}' belongs to a subcommand: write it after the subcommand's name "
                "(rotkit {} {} ...)",
                name, s->get_name(), name);
        }
        return fmt::format("unknown option '{}'{}", name, did_you_mean(name, known));
      }
      return fmt::format("{}: unknown option '{}'{}", sub->get_name(), name,
                         did_you_mean(name, known));
    }
    if (arg.starts_with("-") || number || sub) continue;
    if (std::find(names.begin(), names.end(), arg) == names.end())
      return fmt::format("unknown subcommand '{}'{}", arg, did_you_mean(arg, names));
    sub = app.get_subcommand(std::string(arg));
  }
  return {};
}

namespace {

// CLI11's words for a wrong count of a subcommand's two inputs ("files is required", "files: At
// Most 2 required but received 3") in the subcommand's: "ape: expected two inputs, REF and EST;
// got 3", the inputs named as its help names them ("REF and EST: two files, ..."). Empty for
// any other error.
std::string explain_inputs_error(const CLI::App& app, const CLI::ParseError& error,
                                 const std::string& sub) {
  const CLI::App* s = sub.empty() ? nullptr : app.get_subcommand(sub);
  const CLI::Option* files = s ? s->get_option_no_throw("files") : nullptr;
  if (!files) return {};
  const std::string_view what = error.what();
  std::string_view got;
  if (what == "files is required")
    got = "none";
  else if (what.starts_with("files: At ") && what.find(" required but received ") != what.npos)
    got = what.substr(what.rfind(' ') + 1);
  else
    return {};
  const auto names = two_input_names(files->get_description());
  if (!names) return {};
  return two_inputs_message(sub, names->first + " and " + names->second, got);
}

class UsageFormatter : public CLI::Formatter {
 public:
  // The usage line: "REF EST" (or "[REF EST]"), not "files(2x)".
  std::string make_option_usage(const CLI::Option* opt) const override {
    const auto names = two_input_names(opt->get_description());
    if (!names) return CLI::Formatter::make_option_usage(opt);
    const std::string both = names->first + " " + names->second;
    return opt->get_required() ? both : "[" + both + "]";
  }
  // The Positionals section: "REF EST REQUIRED", not "files FILE x 2 REQUIRED".
  std::string make_option_name(const CLI::Option* opt, bool is_positional) const override {
    const auto names = is_positional ? two_input_names(opt->get_description()) : std::nullopt;
    if (!names) return CLI::Formatter::make_option_name(opt, is_positional);
    return names->first + " " + names->second;
  }
  std::string make_option_opts(const CLI::Option* opt) const override {
    if (!opt->get_positional() || !two_input_names(opt->get_description()))
      return CLI::Formatter::make_option_opts(opt);
    return opt->get_required() ? " " + get_label("REQUIRED") : "";
  }
};

}  // namespace

std::optional<std::pair<std::string, std::string>> two_input_names(std::string_view description) {
  const std::string_view head = description.substr(0, description.find(':'));
  const size_t at = head.find(" and ");
  if (head.size() == description.size() || at == std::string_view::npos) return std::nullopt;
  const std::string_view a = head.substr(0, at), b = head.substr(at + 5);
  const auto is_name = [](std::string_view w) {
    return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
      return std::isupper(static_cast<unsigned char>(c)) != 0;
    });
  };
  if (!is_name(a) || !is_name(b)) return std::nullopt;
  return std::pair{std::string(a), std::string(b)};
}

std::shared_ptr<CLI::Formatter> usage_formatter() {
  return std::make_shared<UsageFormatter>();
}

std::string explain_usage_error(const CLI::App& app, const CLI::ParseError& error, int argc,
                                const char* const* argv, const std::string& sub) {
  const std::string prefix = sub.empty() ? "" : sub + ": ";
  // An unknown option is said first: a value given to it also counts as a positional too many
  // ("rpe REF EST --metric x": "files: At Most 2 required but received 3").
  const bool is_extras = dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr;
  if (is_extras || dynamic_cast<const CLI::ArgumentMismatch*>(&error) != nullptr)
    if (std::string found = unknown_name(app, argc, argv); !found.empty()) return found;
  if (std::string inputs = explain_inputs_error(app, error, sub); !inputs.empty()) return inputs;
  // CLI11 2.3 joins the unexpected arguments last first; say them in the order given.
  const std::vector<std::string> extras =
      is_extras ? app.remaining(true) : std::vector<std::string>{};
  if (extras.empty()) return prefix + error.what();
  std::string list;
  for (const auto& e : extras)
    list += (list.empty() ? "" : " ") + e;
  return fmt::format("{}The following argument{} not expected: {}", prefix,
                     extras.size() == 1 ? " was" : "s were", list);
}

Runner setup_commands_dump(CLI::App& app) {
  app.group("");  // hidden from --help, from the listing and from suggestions
  const CLI::App* parent = app.get_parent();
  return [parent](Context& ctx) {
    const std::string text = command_listing(*parent);
    ctx.out.buffer().append(text.data(), text.data() + text.size());
    return 0;
  };
}

}  // namespace rotkit::cli
