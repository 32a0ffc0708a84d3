#include "support/output_rows.hpp"

#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

#include "cli/literal.hpp"
#include "io/number.hpp"

namespace rotkit::testing {

std::vector<std::vector<double>> rows_of(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<double> v;
    std::string bad;
    if (!cli::parse_number_list(line, v, bad)) throw std::runtime_error("not numbers: " + line);
    rows.push_back(v);
  }
  return rows;
}

std::vector<TimedQuat> time_quat_rows(const std::string& csv) {
  std::vector<TimedQuat> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');)
      f.push_back(x);
    double v[4];
    if (f.size() != 5) throw std::runtime_error("not a time and a quaternion: " + line);
    for (int i = 0; i < 4; ++i)
      if (!io::parse_double(f[i + 1], v[i]))
        throw std::runtime_error("not a time and a quaternion: " + line);
    rows.push_back({f[0], Quat(v[0], v[1], v[2], v[3])});
  }
  return rows;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

std::vector<std::string> first_fields(const std::string& csv) {
  std::vector<std::string> out;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line))
    out.push_back(line.substr(0, line.find(',')));
  return out;
}

Quat quat_at(const std::vector<double>& row, size_t at) {
  return Quat(row.at(at), row.at(at + 1), row.at(at + 2), row.at(at + 3));
}

std::string literal(const Quat& q) {
  return fmt::format("quat={},{},{},{}", q.w(), q.x(), q.y(), q.z());
}

std::string literal(const Pose& p) {
  return fmt::format("pose={},{},{},{},{},{},{}", p.translation.x(), p.translation.y(),
                     p.translation.z(), p.rotation.w(), p.rotation.x(), p.rotation.y(),
                     p.rotation.z());
}

}  // namespace rotkit::testing
