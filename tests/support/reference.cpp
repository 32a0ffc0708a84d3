#include "support/reference.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace rotkit::testing {

const nlohmann::json& reference(const std::string& file) {
  static std::map<std::string, nlohmann::json> cache;
  const auto it = cache.find(file);
  if (it != cache.end()) return it->second;
  const std::string path = std::string(ROTKIT_TEST_DIR) + "/reference/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return cache.emplace(file, nlohmann::json::parse(in)).first->second;
}

std::string reference_text(const std::string& file) {
  const std::string path = std::string(ROTKIT_TEST_DIR) + "/reference/" + file;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<ImuSample> reference_imu_log(const std::string& file) {
  std::stringstream text(reference_text(file));
  std::vector<ImuSample> out;
  std::string line;
  std::getline(text, line);  // header
  while (std::getline(text, line)) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');)
      v.push_back(std::stod(f));
    if (v.size() != 10)
      throw std::runtime_error(file + ": a row of " + std::to_string(v.size()) +
                               " numbers, not 10");
    out.push_back({v[0], Vec3(v[1], v[2], v[3]), Vec3(v[4], v[5], v[6]), Vec3(v[7], v[8], v[9])});
  }
  return out;
}

const nlohmann::json& operation_cases(const std::string& op, size_t at_least) {
  const nlohmann::json& cases = reference("operations.json").at(op);
  if (cases.size() < at_least)
    throw std::runtime_error("operations.json has " + std::to_string(cases.size()) + " cases of " +
                             op + ", expected at least " + std::to_string(at_least));
  return cases;
}

Quat quat_wxyz(const nlohmann::json& wxyz) {
  return Quat(wxyz.at(0).get<double>(), wxyz.at(1).get<double>(), wxyz.at(2).get<double>(),
              wxyz.at(3).get<double>());
}

}  // namespace rotkit::testing
