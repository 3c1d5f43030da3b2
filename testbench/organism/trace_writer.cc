#include "orgsim/testbench/trace_writer.h"

#include <algorithm>
#include <cinttypes>

namespace orgsim::testbench {

bool TraceWriter::open_part(const std::string& path) {
  close();
  out_ = std::fopen(path.c_str(), "w");
  part_ = out_ != nullptr;
  events_ = 0;
  return part_;
}

bool TraceWriter::merge_part(const std::string& path, const sc_core::sc_time& before,
                             std::string* error) {
  std::FILE* in = std::fopen(path.c_str(), "r");
  if (!in) {
    *error = "cannot read " + path;
    return false;
  }
  std::string line;
  char buf[65536];
  while (std::fgets(buf, sizeof buf, in)) {
    line += buf;
    if (line.empty() || line.back() != '\n') continue;  // a longer line: read on
    line.pop_back();
    unsigned long long ps = 0;
    int pid = 0, tid = 0, used = 0;
    if (std::sscanf(line.c_str(), "%llu %d %d %n", &ps, &pid, &tid, &used) == 3 && used > 0) {
      const sc_core::sc_time ts = sc_core::sc_time::from_value(ps);
      if (ts < before) hold(ts, pid, tid, line.substr(size_t(used)));
    }
    line.clear();
  }
  std::fclose(in);
  return true;
}

bool TraceWriter::open(const std::string& path) {
  close();
  part_ = false;
  out_ = std::fopen(path.c_str(), "w");
  if (!out_) return false;
  std::fputs("{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n", out_);
  events_ = 0;
  return true;
}

void TraceWriter::close() {
  if (!out_) return;
  release(sc_core::sc_max_time());
  for (const Held& h : held_) write_held(h);  // those at sc_max_time itself
  held_.clear();
  if (part_) {
    std::fclose(out_);
    out_ = nullptr;
    return;
  }
  std::fputs("\n]}\n", out_);
  std::fclose(out_);
  out_ = nullptr;
}

void TraceWriter::flush() {
  if (out_) std::fflush(out_);
}

void TraceWriter::hold(const sc_core::sc_time& ts, int pid, int tid, std::string text) {
  held_.push_back({ts, pid, tid, std::move(text)});
}

void TraceWriter::release(const sc_core::sc_time& watermark) {
  if (!out_) return;
  auto before = [](const Held& a, const Held& b) {
    if (a.ts != b.ts) return a.ts < b.ts;
    if (a.pid != b.pid) return a.pid < b.pid;
    if (a.tid != b.tid) return a.tid < b.tid;
    return a.text < b.text;
  };
  std::sort(held_.begin(), held_.end(), before);
  size_t n = 0;
  while (n < held_.size() && held_[n].ts < watermark) write_held(held_[n++]);
  held_.erase(held_.begin(), held_.begin() + long(n));
}

void TraceWriter::write_held(const Held& h) {
  if (part_) {
    std::fprintf(out_, "%llu %d %d %s\n", static_cast<unsigned long long>(h.ts.value()), h.pid,
                 h.tid, h.text.c_str());
    ++events_;
    return;
  }
  begin_event();
  std::fputs(h.text.c_str(), out_);
}

void TraceWriter::begin_event() {
  if (events_++) std::fputs(",\n", out_);
}

std::string TraceWriter::escape(const std::string& s) {
  std::string r;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      r += '\\';
      r += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      r += b;
    } else {
      r += c;
    }
  }
  return r;
}

std::string TraceWriter::micros(const sc_core::sc_time& t) {
  // Picoseconds to microseconds with six decimals, exactly.
  const uint64_t ps = t.value();
  char b[40];
  std::snprintf(b, sizeof b, "%" PRIu64 ".%06" PRIu64, ps / 1000000, ps % 1000000);
  return b;
}

void TraceWriter::process_name(int pid, const std::string& name, int sort_index) {
  if (!out_ || part_) return;
  begin_event();
  std::fprintf(
      out_,
      "{\"ph\":\"M\",\"pid\":%d,\"tid\":0,\"name\":\"process_name\",\"args\":{\"name\":\"%s\"}}",
      pid, escape(name).c_str());
  begin_event();
  std::fprintf(out_,
               "{\"ph\":\"M\",\"pid\":%d,\"tid\":0,\"name\":\"process_sort_index\",\"args\":{"
               "\"sort_index\":%d}}",
               pid, sort_index);
}

void TraceWriter::thread_name(int pid, int tid, const std::string& name) {
  if (!out_ || part_) return;
  begin_event();
  std::fprintf(
      out_,
      "{\"ph\":\"M\",\"pid\":%d,\"tid\":%d,\"name\":\"thread_name\",\"args\":{\"name\":\"%s\"}}",
      pid, tid, escape(name).c_str());
}

void TraceWriter::span(int pid, int tid, const std::string& name, const sc_core::sc_time& start,
                       const sc_core::sc_time& end, const std::string& args_json) {
  if (!out_) return;
  const sc_core::sc_time dur = end > start ? end - start : sc_core::SC_ZERO_TIME;
  std::string t = "{\"ph\":\"X\",\"pid\":" + std::to_string(pid) +
                  ",\"tid\":" + std::to_string(tid) + ",\"name\":\"" + escape(name) +
                  "\",\"ts\":" + micros(start) + ",\"dur\":" + micros(dur);
  if (!args_json.empty()) t += ",\"args\":" + args_json;
  t += '}';
  hold(start, pid, tid, std::move(t));
}

void TraceWriter::instant(int pid, int tid, const std::string& name, const sc_core::sc_time& at,
                          const std::string& args_json) {
  if (!out_) return;
  std::string t = "{\"ph\":\"i\",\"s\":\"t\",\"pid\":" + std::to_string(pid) +
                  ",\"tid\":" + std::to_string(tid) + ",\"name\":\"" + escape(name) +
                  "\",\"ts\":" + micros(at);
  if (!args_json.empty()) t += ",\"args\":" + args_json;
  t += '}';
  hold(at, pid, tid, std::move(t));
}

void TraceWriter::flow_start(int pid, int tid, uint64_t id, const sc_core::sc_time& at) {
  if (!out_) return;
  hold(at, pid, tid,
       "{\"ph\":\"s\",\"cat\":\"ethernet\",\"name\":\"frame\",\"pid\":" + std::to_string(pid) +
           ",\"tid\":" + std::to_string(tid) + ",\"id\":" + std::to_string(id) +
           ",\"ts\":" + micros(at) + "}");
}

void TraceWriter::flow_end(int pid, int tid, uint64_t id, const sc_core::sc_time& at) {
  if (!out_) return;
  hold(at, pid, tid,
       "{\"ph\":\"f\",\"bp\":\"e\",\"cat\":\"ethernet\",\"name\":\"frame\",\"pid\":" +
           std::to_string(pid) + ",\"tid\":" + std::to_string(tid) +
           ",\"id\":" + std::to_string(id) + ",\"ts\":" + micros(at) + "}");
}

}  // namespace orgsim::testbench
