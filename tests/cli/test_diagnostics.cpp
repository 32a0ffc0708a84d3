// Diagnostics' recorder (EST's messages held until REF's are out): replayed, the same lines and
// counts as the calls made directly (it keeps only the first rows of a kind, and counts the rest).
#include <string>

#include <catch2/catch.hpp>

#include "cli/diagnostics.hpp"

using rotkit::cli::Diagnostics;

namespace {

/// Calls of a reader: warnings of two kinds on many rows, a note between them.
void report(Diagnostics& d, int rows) {
  for (int k = 0; k < rows; ++k) {
    d.warn("est.txt:" + std::to_string(k + 1) + ": quaternion norm is not 1", "est.txt: norm");
    if (k == 2) d.note("est.txt:3: 1 repeated time kept");
    if (k % 2 == 0) d.warn("est.txt:" + std::to_string(k + 1) + ": matrix", "est.txt: matrix");
  }
}

}  // namespace

TEST_CASE("diagnostics: a recorder replays the lines and counts of the calls made directly",
          "[diagnostics]") {
  for (const int rows : {1, 3, 4, 100000}) {
    std::string direct_text, replayed_text;
    Diagnostics direct(&direct_text), replayed(&replayed_text);
    for (Diagnostics* d : {&direct, &replayed})
      d->warn("ref.txt:7: quaternion norm is not 1", "est.txt: norm");  // the same kind before
    report(direct, rows);
    Diagnostics recorder = Diagnostics::recorder();
    report(recorder, rows);
    CHECK(replayed_text == "rotkit: warning: ref.txt:7: quaternion norm is not 1\n");
    recorder.replay_into(replayed);
    recorder.warn("est.txt:999999: matrix", "est.txt: matrix");  // forwarded after the replay
    direct.warn("est.txt:999999: matrix", "est.txt: matrix");
    direct.finish();
    replayed.finish();
    INFO(rows);
    CHECK(replayed_text == direct_text);
    CHECK(replayed.warnings() == direct.warnings());
    if (rows == 100000)
      CHECK(direct_text.find("99998 more rows: est.txt: norm (100001 in all)") !=
            std::string::npos);
  }
}
