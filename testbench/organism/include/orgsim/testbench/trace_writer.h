// trace.json in the Chrome trace-event format that Perfetto and
// chrome://tracing load (the "JSON Object Format": {"traceEvents": [...]}).
// Events are held until release(): the caller promises that no later event
// starts before the watermark it gives, and the writer sorts what lies before
// it by (time, process, thread, text), so the file's order does not depend on
// which SystemC process the kernel happened to run first. close() writes the
// rest and the object's end, so the file is valid JSON after it — also after
// SIGINT. Timestamps are microseconds printed from integer picoseconds.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <systemc>
#include <vector>

namespace orgsim::testbench {

class TraceWriter {
 public:
  TraceWriter() = default;
  ~TraceWriter() { close(); }
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  bool open(const std::string& path);
  // A part of a distributed run: release() writes "<ps> <pid> <tid> <event>"
  // lines, metadata is left to the merge, close() adds nothing. merge()
  // then writes the events of every part as one open() file would.
  bool open_part(const std::string& path);
  // Holds every event of the part files (complete up to `before`) for the
  // next release/close of this writer.
  bool merge_part(const std::string& path, const sc_core::sc_time& before, std::string* error);
  bool is_open() const { return out_ != nullptr; }
  void close();
  void flush();

  // Metadata: names of a process (a module) and of a thread (a track).
  void process_name(int pid, const std::string& name, int sort_index);
  void thread_name(int pid, int tid, const std::string& name);
  // A complete span ("X").
  void span(int pid, int tid, const std::string& name, const sc_core::sc_time& start,
            const sc_core::sc_time& end, const std::string& args_json = "");
  // An instant ("i", thread scope).
  void instant(int pid, int tid, const std::string& name, const sc_core::sc_time& at,
               const std::string& args_json = "");
  // Flow events binding two spans ("s" at the start of the sending span,
  // "f" with binding point "e" at the enclosing receiving span).
  void flow_start(int pid, int tid, uint64_t id, const sc_core::sc_time& at);
  void flow_end(int pid, int tid, uint64_t id, const sc_core::sc_time& at);

  // Writes the held events that start before `watermark`, in order.
  void release(const sc_core::sc_time& watermark);
  size_t held() const { return held_.size(); }

  uint64_t events() const { return events_; }
  static std::string escape(const std::string& s);
  static std::string micros(const sc_core::sc_time& t);

 private:
  void begin_event();
  void hold(const sc_core::sc_time& ts, int pid, int tid, std::string text);
  struct Held {
    sc_core::sc_time ts;
    int pid, tid;
    std::string text;
  };
  std::vector<Held> held_;
  void write_held(const Held& h);
  std::FILE* out_ = nullptr;
  bool part_ = false;
  uint64_t events_ = 0;
};

}  // namespace orgsim::testbench
