#pragma once
/// Warnings and non-fatal errors of a run, printed one line each on stderr as
/// `rotkit: warning: <input>:<line>: <what>` / `rotkit: error: ...`. The same warning repeated
/// on many rows is printed for the first few rows and then summarized with a count at the end.
/// The words "error" and "warning" are coloured (bold red, bold magenta, as gcc does) only when
/// stderr is a terminal, TERM is not "dumb" and NO_COLOR is unset or empty (no-color.org).
/// Every line rotkit writes to stderr goes through one Diagnostics of the run (cli/app.hpp).
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rotkit::cli {

/// Whether rotkit colours its messages on a stderr that is (or is not) a terminal, see above.
bool colour_messages(bool stderr_is_terminal);
/// "rotkit: error: " or "rotkit: warning: ", coloured when `colour`.
std::string message_prefix(bool error, bool colour);

class Diagnostics {
 public:
  /// capture: collect the text instead of writing it to the process's stderr (nullptr).
  /// colour: colour the words "error" and "warning" (colour_messages).
  explicit Diagnostics(std::string* capture = nullptr, bool colour = false)
      : capture_(capture), colour_(colour) {}

  /// A recorder: it prints nothing and keeps every warning, note, error and line, in order,
  /// until replay_into(); of the warnings of one kind only the first kShown (the rest, which
  /// would only be counted, are counted: constant memory for a warning on every row). For a reader
  /// on a second thread whose messages must come after those of the reader before it, as if it had
  /// run after it (ape's EST after REF).
  static Diagnostics recorder() {
    Diagnostics d;
    d.recording_ = true;
    return d;
  }
  /// Gives what a recorder kept to `to` (which applies its own quiet and repeat counting) and
  /// forwards to `to` whatever comes later. Does nothing for a Diagnostics that is not one.
  void replay_into(Diagnostics& to);

  void set_quiet(bool quiet) { quiet_ = quiet; }
  /// A warning about one row; `kind` groups repeats (e.g. "quaternion normalized").
  void warn(std::string_view located_what, std::string_view kind);
  /// A warning printed once, unconditionally of kind.
  void note(std::string_view what);
  /// An error line ("rotkit: error: " + text); counts toward errors().
  void error(std::string_view located_what);
  /// A line as it is (no prefix), such as a hint after an error.
  void line(std::string_view text);
  /// Prints the summaries of repeated warnings.
  void finish();
  size_t errors() const { return errors_; }
  size_t warnings() const { return warnings_; }

  /// How many rows of one kind are printed before the rest is only counted.
  static constexpr size_t kShown = 3;

 private:
  void emit(std::string_view line);
  /// `n` more warnings of `kind` past the first kShown: counted, never printed.
  void count_repeats(const std::string& kind, size_t n);

  /// What a recorder keeps of one call.
  struct Recorded {
    enum class Call : unsigned char { warn, note, error, line } call;
    std::string text;
    std::string kind;  ///< warn's
  };

  std::string* capture_;
  bool recording_ = false;
  Diagnostics* forward_ = nullptr;  ///< a recorder after replay_into
  std::vector<Recorded> recorded_;
  std::map<std::string, size_t, std::less<>> recorded_counts_;  ///< a recorder's warnings by kind
  bool colour_;
  bool quiet_ = false;
  size_t errors_ = 0, warnings_ = 0;
  std::map<std::string, size_t, std::less<>> counts_;
};

}  // namespace rotkit::cli
