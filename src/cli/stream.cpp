#include "cli/stream.hpp"

#include <algorithm>
#include <iterator>

#include <fmt/format.h>

#include "cli/row_pipeline.hpp"
#include "cli/row_source.hpp"

namespace rotkit::cli {

namespace {

class GeneratedSource : public io::ByteSource {
 public:
  explicit GeneratedSource(std::function<bool(std::string&)> next) : next_(std::move(next)) {}
  size_t read(char* buf, size_t n) override {
    while (pos_ == pending_.size()) {
      if (done_) return 0;
      pending_.clear();
      pos_ = 0;
      std::string line;
      if (!next_(line)) {
        done_ = true;
        return 0;
      }
      pending_ = std::move(line);
      pending_ += '\n';
    }
    const size_t k = std::min(n, pending_.size() - pos_);
    std::copy_n(pending_.data() + pos_, k, buf);
    pos_ += k;
    return k;
  }

 private:
  std::function<bool(std::string&)> next_;
  std::string pending_;
  size_t pos_ = 0;
  bool done_ = false;
};

}  // namespace

std::unique_ptr<io::ByteSource> generated_source(std::function<bool(std::string& line)> next) {
  return std::make_unique<GeneratedSource>(std::move(next));
}

int run_generated(const CommonOptions& o, const Representation& to, std::string name, Context& ctx,
                  std::function<bool(std::string& line)> next) {
  CommonOptions common = o;
  common.columns.clear();
  RowInput in;
  Representation from;
  if (to.has_translation()) {
    from.kind = RepKind::pose;
    in.bytes = generated_source(std::move(next));
  } else {
    // Rotations only: drop tx, ty, tz (the 7th to 5th fields from the end), so that nothing
    // passes through in their place.
    from.kind = RepKind::quat;
    in.bytes = generated_source([next = std::move(next)](std::string& line) {
      if (!next(line)) return false;
      size_t end = line.size();
      for (int k = 0; k < 4; ++k)
        end = line.rfind(',', end - 1);
      size_t begin = end;
      for (int k = 0; k < 3; ++k)
        begin = begin == 0 ? std::string::npos : line.rfind(',', begin - 1);
      begin = begin == std::string::npos ? 0 : begin + 1;
      line.erase(begin, end + 1 - begin);
      return true;
    });
  }
  in.name = std::move(name);
  in.from_arguments = true;
  RowSource source(std::move(in), common, from, RowSpec{}, ctx);
  RowSink sink(common, to, ctx);
  return run_rows(source, sink, nullptr, RowRun{});
}

void append_pose_fields(std::string& line, const Pose& pose) {
  const Vec3& t = pose.translation;
  const Quat& q = pose.rotation;
  fmt::format_to(std::back_inserter(line), "{},{},{},{},{},{},{}", t.x(), t.y(), t.z(), q.w(),
                 q.x(), q.y(), q.z());
}

}  // namespace rotkit::cli
