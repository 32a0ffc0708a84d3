#pragma once
/// --columns: which fields of a row hold the numbers of a rotation (or a vector, a time).
/// A spec is a comma-separated list of 1-based indices, ranges (2-8) and header names
/// (a name also matches a header field written with a unit suffix, "q_RS_w" matches
/// "q_RS_w []"). An empty spec takes the last `count` fields (trailing empty fields, left by a
/// trailing delimiter, are skipped).
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rotkit::cli {

/// A --columns spec that does not fit the input: a usage error (exit 2).
class ColumnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A --columns spec with the '#' at the start of each entry dropped ("#timestamp" names the
/// field "timestamp" of the header "#timestamp [ns],..."; the reader removes the header's '#').
std::string without_hash(std::string_view spec);

/// Resolves `spec` to 0-based field indices. `counts` lists the acceptable numbers of fields (a
/// transform takes 12 or 16; the default picks the largest that fits); empty: any number of a
/// non-empty spec (--keep). Throws ColumnError.
std::vector<size_t> resolve_columns(std::string_view spec, const std::vector<std::string>& names,
                                    size_t field_count, const std::vector<int>& counts,
                                    std::string_view what);

/// Parses one entry of a spec as a single field (index or name); for --columns T,X,Y,Z style
/// lists where each entry names one field.
size_t resolve_field(std::string_view entry, const std::vector<std::string>& names,
                     size_t field_count, std::string_view what);

}  // namespace rotkit::cli
