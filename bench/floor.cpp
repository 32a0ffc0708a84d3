// The benchmark's floor: reads the same rows with the same reader, parses the same fields with
// the same number parser and prints the same count of numbers with the same writer as rotkit,
// with no rotation logic. rotkit's throughput is reported as a ratio to this program's.
//
//   rotkit_floor IN OUT < input > output
// parses the last IN fields of every data row as numbers and writes the leading fields through,
// then OUT numbers (the parsed ones, cycled); headers and comments pass through.
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "io/errors.hpp"
#include "io/number.hpp"
#include "io/record_reader.hpp"
#include "io/writer.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fputs("usage: rotkit_floor IN OUT < input > output\n", stderr);
    return 2;
  }
  const size_t n_in = std::strtoul(argv[1], nullptr, 10);
  const size_t n_out = std::strtoul(argv[2], nullptr, 10);
  using namespace rotkit::io;
  try {
    RecordReader reader(open_input("-"), "<stdin>");
    OutputSink sink(1);
    Record rec;
    std::unique_ptr<RecordWriter> writer;
    double values[16];
    while (reader.next(rec)) {
      if (!writer) {
        OutputOptions o;
        if (reader.format() == InputFormat::jsonl) o.format = OutputFormat::jsonl;
        if (reader.format() == InputFormat::whitespace) o.format = OutputFormat::ssv;
        writer = std::make_unique<RecordWriter>(sink, o);
      }
      if (rec.kind != Record::Kind::data) {
        writer->raw_line(rec.text);
        continue;
      }
      const size_t nf = rec.fields.size();
      if (nf < n_in) return 1;
      for (size_t k = 0; k < n_in; ++k)
        if (!parse_double(rec.fields[nf - n_in + k], values[k])) return 1;
      writer->begin_row();
      for (size_t k = 0; k + n_in < nf; ++k)
        writer->raw_field(rec.fields[k], reader.is_json());
      for (size_t k = 0; k < n_out; ++k)
        writer->number_field(values[k % n_in]);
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
