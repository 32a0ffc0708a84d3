#include "cli/row_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "cli/parallel.hpp"
#include "core/pose.hpp"
#include "io/errors.hpp"

namespace rotkit::cli {

namespace {

// The step on a decoded row, then the check that its result can be written: a product or a
// rotated vector can overflow (translations near 1e308), an error and not inf. Without a step
// the row is as decoded, hence finite (decode's numbers are, and so is a pose decoded from
// finite numbers); the sink checks its own encoding.
void step_row(const RowSource& source, const RowStep& step, const RowRun& run, Row& row) {
  if (!step) return;
  const RowLayout& layout = source.layout();
  RowError error;
  if (!step(row, error))
    source.fail(row,
                error.number == RowLayout::npos ? error.number : layout.number_cols[error.number],
                error.what);
  bool numbers_finite = true;
  for (double x : row.numbers())
    numbers_finite = numbers_finite && std::isfinite(x);
  if (numbers_finite && all_finite(row.pose)) return;
  size_t col = RowLayout::npos;
  if (!numbers_finite && run.write_numbers)
    col = layout.number_cols[0];
  else if (!layout.rotation_cols.empty())
    col = layout.rotation_cols[0];
  source.fail(row, col, kOverflow);
}

// Block-parallel mode after the first data row: rows independent of each other (run.parallel
// or no step), each written in place, and block_parallel_ok.
bool parallel_ok(const RowSource& source, const RowSink& sink, const RowStep& step,
                 const RowRun& run) {
  return (run.parallel || !step) && run.write_rows && !run.summary &&
         block_parallel_ok(source, sink);
}

// One block of whole lines on a worker thread: the work of the sequential loop on each line,
// into the block's own output. Changes neither the source nor the sink.
void process_block(const RowSource& source, const RowSink& sink, const RowStep& step,
                   const RowRun& run, const std::string& chunk, size_t first_line, BlockResult& r) {
  BlockOutput output(sink, r);
  for_each_block_row(source, chunk, first_line, r, [&](Row& row) {
    if (row.kind == Row::Kind::data) {
      source.decode(row, &r);
      step_row(source, step, run, row);
      sink.write_in_place(source, row, output.writer, r);
    } else {
      output.writer.raw_line(row.text);
    }
  });
}

// The first data row's layout is known: the output's fields and header.
void start_rows(const RowSource& source, RowSink& sink, const RowRun& run) {
  if (!run.write_rows) return;
  InPlaceLayout layout = in_place_layout(source, sink.to(), run.write_rotation, run.write_numbers);
  const size_t time_col = source.layout().time_col;
  const auto time_written = [&] {
    for (const OutputField& f : layout.fields)
      if (f.kind == OutputField::Kind::input && f.index == time_col) return true;
    return false;
  };
  if (run.time_out.active && time_col != RowLayout::npos && !time_written())
    throw UsageError(
        fmt::format("--time-unit-out: the time, field {}, is not written (--keep)", time_col + 1));
  sink.open(source);
  for (size_t i = 0; i < layout.fields.size() && i < layout.names.size(); ++i)
    if (layout.fields[i].kind == OutputField::Kind::input && layout.fields[i].index == time_col)
      layout.names[i] = sink.time_name(layout.names[i]);
  sink.write_headers(source, layout.names, HeaderLines::all, &layout);
  sink.set_in_place(std::move(layout), time_col);
}

// After the last row: the held lines of an input without data rows, or the summary row.
void end_rows(const RowSource& source, RowSink& sink, const RowRun& run) {
  sink.open(source);
  if (!source.has_layout() && run.write_rows) sink.write_headers(source, {}, HeaderLines::all);
  if (run.summary) {
    Pose pose;
    std::string error;
    if (!run.summary(pose, error)) throw io::ParseError(source.input_name(), 0, "", error);
    sink.write_headers(source, field_names(sink.to()), HeaderLines::names_only);
    sink.write_pose(pose, source.input_name(), 0);
  }
  sink.finish();
}

}  // namespace

bool block_parallel_ok(const RowSource& source, const RowSink& sink) {
  return resolve_threads(source.options().threads) > 1 && !source.is_json() &&
         sink.writer().options().format != io::OutputFormat::json &&
         !source.context().out.line_buffered();
}

BlockOutput::BlockOutput(const RowSink& sink, BlockResult& block)
    : bytes(&block.out), writer(bytes, sink.writer().options()) {
  writer.set_names(sink.writer().names());
}

int run_block_parallel(RowSource& source, RowSink& sink, const BlockFn& fn, size_t block_bytes) {
  Context& ctx = source.context();
  int status = 0;
  std::optional<io::ParseError> stop;
  run_blocks(
      resolve_threads(source.options().threads),
      [&](std::string& chunk, size_t& first_line) {
        return source.read_block(chunk, first_line, block_bytes);
      },
      fn,
      [&](BlockResult& r) {
        ctx.out.write_bytes(r.out);
        for (const auto& ev : r.events) {
          if (ev.is_error) {
            ctx.diag.error(ev.text);
            status = 1;
          } else {
            ctx.diag.warn(ev.text, ev.group);
          }
        }
        sink.add_gimbal_rows(r.gimbal_rows);
        if (r.error) {
          stop = r.error;
          return false;
        }
        return true;
      });
  if (stop) throw *stop;
  return status;
}

int run_rows(RowSource& source, RowSink& sink, const RowStep& step, const RowRun& run) {
  int status = 0;
  bool parallel_decided = false;
  Row row;
  while (true) {
    try {
      if (!source.next(row)) break;
      sink.open(source);
      if (row.kind == Row::Kind::comment) {
        if (run.write_rows) sink.write_comment(row.text);
        continue;
      }
      if (!source.has_layout()) {
        source.resolve_layout(row);
        start_rows(source, sink, run);
      }
      source.decode(row);
      step_row(source, step, run, row);
      if (run.write_rows) sink.write_in_place(source, row);
      // Decided once, after the first good data row: nothing it depends on changes later.
      if (!parallel_decided) {
        parallel_decided = true;
        if (parallel_ok(source, sink, step, run)) {
          const BlockFn fn = [&](const std::string& chunk, size_t first_line, BlockResult& r) {
            process_block(source, sink, step, run, chunk, first_line, r);
          };
          status = std::max(status, run_block_parallel(source, sink, fn));
          break;
        }
      }
    } catch (const io::ParseError& e) {
      if (!source.options().skip_invalid) {
        // A summary (mean) writes nothing before its row: no empty JSON document either.
        sink.finish(!run.summary);
        throw;
      }
      // The reader stops by itself after an error it cannot read past (a truncated document).
      source.context().diag.error(e.located());
      status = 1;
    }
  }
  end_rows(source, sink, run);
  return status;
}

int run_rows(RowInput input, const CommonOptions& o, const Representation& from,
             const Representation& to, RowSpec spec, Context& ctx, const RowStep& step,
             const RowRun& run) {
  RowSource source(std::move(input), o, from, std::move(spec), ctx);
  RowSink sink(o, to, ctx);
  sink.set_time_output(run.time_out);
  return run_rows(source, sink, step, run);
}

int run_input_rows(const CommonOptions& o, const Representation& from, const Representation& to,
                   Context& ctx, const RowStep& step, const RowRun& run, RowSpec spec) {
  spec.rotation_columns = o.columns;
  return run_rows(open_row_input(o.input, ctx), o, from, to, std::move(spec), ctx, step, run);
}

int write_argument_rows(RowSink& sink, const CommonOptions& o, Context& ctx, size_t count,
                        const ArgumentRow& row) {
  sink.open_arguments();
  int status = 0;
  std::string leading;
  for (size_t i = 0; i < count; ++i) {
    try {
      leading.clear();
      const Pose computed = row(i, leading);
      const size_t line = i + 1;
      const Pose pose = as_decoded(computed, sink.to(), "<args>", line, leading.empty() ? 0 : 1);
      sink.encode(pose, "<args>", line, leading.empty() ? "1" : "2");
      sink.begin_row();
      if (!leading.empty()) sink.text_field(leading, false);
      sink.rotation_fields();
      sink.end_row();
    } catch (const io::ParseError& e) {
      if (!o.skip_invalid) {
        sink.finish();
        throw;
      }
      ctx.diag.error(e.located());
      status = 1;
    }
  }
  sink.finish();
  return status;
}

int write_argument_pose(const CommonOptions& o, const Representation& to, Context& ctx,
                        const Pose& pose) {
  RowSink sink(o, to, ctx);
  return write_argument_rows(sink, o, ctx, 1, [&](size_t, std::string&) { return pose; });
}

}  // namespace rotkit::cli
