// The benchmark's floor: reads the same rows with the same reader, parses the same fields with
// the same number parser and prints the same count of numbers with the same writer as rotkit,
// with no rotation logic. rotkit's throughput is reported as a ratio to this program's.
//
//   rotkit_floor [--math euler|sincos] IN OUT < input > output
// parses the last IN fields of every data row as numbers and writes the leading fields through,
// then OUT numbers (the parsed ones, cycled); headers and comments pass through. JSON object rows
// are written as objects (the leading fields' keys, then v1..vOUT), as rotkit writes them.
//
// --math euler (IN 4, OUT 3): the floor of a quaternion -> Euler angle conversion. Per row it
// makes the libm calls such a conversion cannot avoid and writes their results: the norm of the
// quaternion (one sqrt) and four divisions by it, two hypotenuses carried to twice the precision
// (three fma and one sqrt each, as a correctly rounded hypot needs), one sqrt of their squares
// and three atan2 — the work scipy's as_euler does too. No rotkit code: the floor of the math,
// not a copy of it.
//
// --math sincos (IN 3, OUT 9): the floor of an Euler angle (degrees) -> rotation matrix
// conversion: per row three angles scaled to radians, their sines and cosines (three sincos, as
// scipy's from_euler makes) and the nine entries of R = Rz(a) Ry(b) Rx(c) from them.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"

namespace {

// sqrt(x^2 + y^2) with the squares' rounding errors (fma) folded into one Newton step.
double hypot_dd(double x, double y) {
  const double x2 = x * x, y2 = y * y, s = x2 + y2;
  const double r = std::sqrt(s);
  return r + (std::fma(-r, r, s) + std::fma(x, x, -x2) + std::fma(y, y, -y2)) / (2.0 * r);
}

// The libm work of one quaternion -> three angles; values[0..3] in, values[0..2] out. Not
// inlined: inlined into the row loop, behind its branch on --math, GCC 12 -O3 compiled it as
// code seldom run (each sqrt a call into libm instead of the instruction): a floor slower than
// the work it stands for. rotkit's conversion is a call per row too.
[[gnu::noinline]] void euler_math(double* values) {
  const double n = std::sqrt(values[0] * values[0] + values[1] * values[1] + values[2] * values[2] +
                             values[3] * values[3]);
  const double w = values[0] / n, x = values[1] / n, y = values[2] / n, z = values[3] / n;
  const double a = w - y, b = x + z, c = y + w, d = z - x;
  const double ab = hypot_dd(a, b), cd = hypot_dd(c, d);
  const double m = std::sqrt(ab * ab + cd * cd);
  // Each atan2 once (the compiler does not merge two calls: atan2 may set errno).
  const double half_sum = std::atan2(b, a), half_diff = std::atan2(-d, c);
  values[0] = half_sum + half_diff;
  values[1] = 2.0 * std::atan2(cd, ab) - m;
  values[2] = half_sum - half_diff;
}

// The libm work of three angles in degrees -> a rotation matrix; values[0..2] in, [0..8] out.
// Inlined: its libm calls are calls either way, and its nine results stay in registers.
void sincos_math(double* values) {
  constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
  const double a = values[0] * kRadPerDeg, b = values[1] * kRadPerDeg, c = values[2] * kRadPerDeg;
  const double sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
  const double sc = std::sin(c), cc = std::cos(c);
  const double m[9] = {ca * cb,
                       ca * sb * sc - sa * cc,
                       ca * sb * cc + sa * sc,
                       sa * cb,
                       sa * sb * sc + ca * cc,
                       sa * sb * cc - ca * sc,
                       -sb,
                       cb * sc,
                       cb * cc};
  std::memcpy(values, m, sizeof m);
}

}  // namespace

int main(int argc, char** argv) {
  enum class Math { none, euler, sincos } math = Math::none;
  if (argc > 1 && std::strcmp(argv[1], "--math") == 0) {
    if (argc >= 3 && std::strcmp(argv[2], "euler") == 0) {
      math = Math::euler;
    } else if (argc >= 3 && std::strcmp(argv[2], "sincos") == 0) {
      math = Math::sincos;
    } else {
      std::fputs("rotkit_floor: --math takes 'euler' or 'sincos'\n", stderr);
      return 2;
    }
    argc -= 2;
    argv += 2;
  }
  if (argc != 3) {
    std::fputs("usage: rotkit_floor [--math euler|sincos] IN OUT < input > output\n", stderr);
    return 2;
  }
  const size_t n_in = std::strtoul(argv[1], nullptr, 10);
  const size_t n_out = std::strtoul(argv[2], nullptr, 10);
  if (n_in == 0 || n_in > 16 || (math == Math::euler && (n_in != 4 || n_out != 3)) ||
      (math == Math::sincos && (n_in != 3 || n_out != 9))) {
    std::fputs("rotkit_floor: IN is 1 to 16 (--math euler: IN 4 and OUT 3; sincos: 3 and 9)\n",
               stderr);
    return 2;
  }
  using namespace rotkit::io;
  try {
    RecordReader reader(open_input("-"), "<stdin>");
    OutputSink sink(1);
    Record rec;
    std::unique_ptr<RecordWriter> writer;
    double values[16];
    bool named = false;
    while (reader.next(rec)) {
      if (!writer) {
        OutputOptions o;
        if (reader.format() == InputFormat::jsonl) o.format = OutputFormat::jsonl;
        if (reader.format() == InputFormat::whitespace) o.format = OutputFormat::ssv;
        if (reader.format() == InputFormat::tsv) o.format = OutputFormat::tsv;
        // The input's dialect, as rotkit gives it: its leading fields are copied byte for byte.
        if (!reader.is_json()) o.input_delimiter = reader.delimiter();
        if (reader.format() == InputFormat::semicolon) o.delimiter = ';';
        writer = std::make_unique<RecordWriter>(sink, o);
      }
      if (rec.kind != Record::Kind::data) {
        writer->raw_line(rec.text);
        continue;
      }
      const size_t nf = rec.fields.size();
      if (nf < n_in) return 1;
      if (!named && reader.json_objects()) {
        // Objects out for objects in, as rotkit writes them: the leading fields' keys, then
        // v1, v2, ... (as long as rotkit's Z1, Y2, X3 and qw, qx, ...).
        named = true;
        std::vector<std::string> names(reader.field_names().begin(),
                                       reader.field_names().begin() + (nf - n_in));
        for (size_t k = 0; k < n_out; ++k)
          names.push_back(fmt::format("v{}", k + 1));
        writer->set_names(names);
      }
      for (size_t k = 0; k < n_in; ++k)
        if (!parse_double(rec.fields[nf - n_in + k], values[k])) return 1;
      if (math == Math::euler) euler_math(values);
      if (math == Math::sincos) sincos_math(values);
      writer->begin_row();
      for (size_t k = 0; k + n_in < nf; ++k)
        writer->raw_field(rec.fields[k], reader.is_json());
      const size_t cycle = math == Math::sincos ? n_out : n_in;
      for (size_t k = 0; k < n_out; ++k)
        writer->number_field(values[k % cycle]);
      writer->end_row();
    }
    if (writer) writer->finish();
    sink.flush();
  } catch (const BrokenPipe&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rotkit_floor: %s\n", e.what());
    return 1;
  }
  return 0;
}
