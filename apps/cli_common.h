// SPDX-License-Identifier: Apache-2.0
// What the ddcodec command-line tools (ddgen, ddmeshinfo, ddenc, dddec, ddinfo, ddcmp) share: the
// exit-code table and the one mapping from ddc::StatusCode to it, command-line parsing with CLI11,
// whole-file reading, atomic file writing, a progress line on a terminal, and a small JSON
// writer. Uses only the public API. Not installed; linked into each tool.
#ifndef DDC_APPS_CLI_COMMON_H_
#define DDC_APPS_CLI_COMMON_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "ddcodec/decoder.h"
#include "ddcodec/status.h"

namespace ddc::cli {

// Process exit status of every tool. Documented in apps/README.md and in each --help.
enum class ExitCode : int {
  kOk = 0,
  kUsage = 1,          // bad command line: unknown option, bad value, wrong format name
  kInput = 2,          // an input folder or mesh cannot be read or is malformed; animations
                       // that cannot be compared (different V, triangles or F)
  kCorruptStream = 3,  // a .ddm input is truncated, corrupt, of a newer format version, or
                       // exceeds the decoder's limits
  kOutput = 4,         // the output exists (without --force) or cannot be written
  kTargetMissed = 5,   // ddenc rate control could not reach the target within tolerance
  kCodecFailure = 6,   // encoding or decoding failed (numerical failure, out of memory)
  kInternal = 7,       // a bug: please report it
};

// What a tool was doing when a Status came back; it decides e.g. whether kIoError is an
// input or an output problem.
enum class Phase {
  kUsage,        // checking command-line values (a bad name or range is a usage error)
  kReadInput,    // reading input meshes or files
  kReadStream,   // parsing / decoding a .ddm stream
  kProcess,      // encoding, comparing
  kWriteOutput,  // writing the result
};

// The single StatusCode -> exit code mapping of all tools.
ExitCode ExitCodeFor(const Status& status, Phase phase);

// The exit-code table as help text (appended to every tool's --help).
std::string ExitCodeHelp();

// Prints "TOOL: error: MESSAGE" on stderr and returns the exit code for status in phase.
int Fail(const char* tool, const Status& status, Phase phase);
// Prints "TOOL: error: MESSAGE" on stderr and returns code.
int Fail(const char* tool, ExitCode code, const std::string& message);

// A tool's failure report: always the Fail line on stderr; when `json` is set (the tool's
// --json), also one object on stdout, {"error": {"tool", "exit_code", "status" (the StatusCode
// name, for a Status), "message"}}, so that a script reading stdout learns why it failed.
class FailureReport {
 public:
  FailureReport(const char* tool, bool json) : tool_(tool), json_(json) {}
  int operator()(const Status& status, Phase phase) const;
  int operator()(ExitCode code, const std::string& message) const;

 private:
  void PrintJson(ExitCode code, const char* status_name, const std::string& message) const;
  const char* tool_;
  bool json_;
};

// Parses the command line. Returns -1 when the tool should go on; otherwise the exit code
// to return now (0 after --help / --version, kUsage after a parse error, message printed).
// Adds --version ("TOOL (ddcodec X.Y.Z)") and the exit-code table to the help footer.
int ParseCommandLine(CLI::App* app, const char* tool, int argc, char** argv);

// Whole file into memory. kIoError when it cannot be opened or read (the message names the
// path and the system error), kInvalidArgument when it is a folder.
Result<std::vector<uint8_t>> ReadFileBytes(const std::string& path);

bool PathExists(const std::string& path);
bool IsDirectory(const std::string& path);
bool IsRegularFile(const std::string& path);
// A folder that does not exist or holds no entries.
bool IsMissingOrEmptyDirectory(const std::string& path);

// Fails early (kIoError) when `path` exists and force is false, or is a folder or another
// non-regular file (device, FIFO, socket; a symbolic link is replaced, not followed), or its
// folder is missing or not writable; so that a tool refuses before doing the work, not after.
// WriteFileAtomically checks again.
Status CheckOutputFile(const std::string& path, bool force);

// Writes bytes to path atomically: into a temporary file in the same folder (mkstemp), fsync,
// then renamed onto path; without force, an existing path is never replaced (link(2), so a
// file created meanwhile is not clobbered either). On any error the temporary file is
// removed and path is untouched; a signal during the write removes it too (see
// InstallSignalHandling).
// Errors: kIoError naming the path and the system error.
Status WriteFileAtomically(const std::string& path, const std::vector<uint8_t>& bytes,
                           bool force);

// Fails early (kIoError) when the output folder `path` cannot be written: it is empty or ends
// in ".", ".." or "/" alone, exists and is not a folder, is a non-empty folder and force is
// false, or its nearest existing ancestor is not writable (missing folders in between are
// created by the write).
Status CheckOutputFolder(const std::string& path, bool force);

// Writes a folder atomically. write(temp) must create the folder `temp` (inside a fresh
// private hidden sibling of path, ".NAME.tmp-PID[-N]/NAME", holding the writer's own
// temporaries too) and fill it. Then temp is moved onto path: a missing path is renamed into
// place; an existing one (empty, or any with force) is swapped with it atomically (renameat2
// RENAME_EXCHANGE, with a move-aside fallback) and the old content removed, so path always
// holds either the old or the new folder, even under SIGKILL. A signal during write() ends
// the process at once after removing the hidden folder (path untouched); during the move it
// waits until the move is done. On error everything created, missing parents included, is
// removed and path is untouched.
// Errors: CheckOutputFolder's, write()'s, and kIoError when the move fails (naming path).
Status WriteFolderAtomically(const std::string& path, bool force,
                             const std::function<Status(const std::string& temp)>& write);

// Test hook: the value of the environment variable DDC_TEST_PAUSE_WRITE_MS (0 when unset or
// not a number of ms up to 600000). When positive, WriteFileAtomically sleeps that long after
// the first 4 KiB (at most half) of its temporary file are written, and WriteFolderAtomically
// after write() returned, before the complete folder is moved into place: tests signal or kill
// a tool mid-write deterministically (tests/apps/no_data_loss_test.sh). No effect when unset.
unsigned TestPauseMs();

// A one-line progress bar on stderr, drawn only when stderr is a terminal and not quiet.
// Update() redraws at most every 50 ms; Done() ends the line with a final message.
class Progress {
 public:
  explicit Progress(bool quiet);
  bool enabled() const { return enabled_; }
  // fraction in [0, 1]; a negative fraction draws a spinner (unknown total).
  void Update(const std::string& label, double fraction, const std::string& detail = "");
  void Done(const std::string& label, const std::string& detail = "");

 private:
  bool enabled_ = false;
  unsigned spin_ = 0;
  std::chrono::steady_clock::time_point last_draw_{};
};

// A line of progress text written by one thread and drawn by another.
class SharedText {
 public:
  void Set(std::string text) {
    std::lock_guard<std::mutex> lock(mutex_);
    text_ = std::move(text);
  }
  std::string Get() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return text_;
  }

 private:
  mutable std::mutex mutex_;
  std::string text_;
};

// Runs work() to completion. When the progress line is enabled, work() runs on a worker
// thread while this thread redraws `label` with a spinner (or the fraction fraction() returns,
// when given and >= 0) and detail->Get() every 100 ms; otherwise work() runs right here.
void RunWithProgress(Progress* progress, const std::string& label, const SharedText* detail,
                     const std::function<void()>& work,
                     const std::function<double()>& fraction = nullptr);

// Signals. InstallSignalHandling (done by RunMain, before any other thread starts) blocks
// SIGINT, SIGTERM and SIGHUP in every thread and hands them to a watcher thread: outside a
// critical section the process then ends at once, as the signal's default action would, after
// removing the temporary file or folder WriteFileAtomically or WriteFolderAtomically may be
// writing; inside one the signal waits
// until the section ends, runs the section's on_interrupt (e.g. removing a folder just
// written) and then ends the process. Signals ignored at start stay ignored. SIGXFSZ is
// ignored, so that a file-size limit makes the write fail (EFBIG, exit 4) instead of killing
// the process.
void InstallSignalHandling();

class CriticalSection {
 public:
  explicit CriticalSection(std::function<void()> on_interrupt);
  ~CriticalSection();  // may end the process (see above)
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;
};

// Runs a tool's main body after InstallSignalHandling, mapping escaping exceptions (which the
// library never throws, but CLI11 or the standard library might) to kCodecFailure
// (std::bad_alloc) or kInternal.
int RunMain(const char* tool, int (*body)(int, char**), int argc, char** argv);
// Seconds since start.
double SecondsSince(std::chrono::steady_clock::time_point start);

// Text taken from a stream (metadata, frame names) made safe for a terminal or a log: control
// characters (C0, DEL, C1), bytes that are not well-formed UTF-8, and '\\' are written as
// \xNN / \\, so that ESC and OSC sequences are shown, never obeyed.
std::string DisplayText(const std::string& text);

// The decoder's limits as the tools that decode (dddec, ddinfo --verify) offer them, for
// streams from untrusted sources: a few hundred bytes can declare a million frames
// (docs/FORMAT.md, "Decoding cost").
struct DecodeLimitOptions {
  uint32_t max_frames = 1u << 16;        // --max-frames
  uint64_t max_memory = uint64_t{2} << 30;  // --max-memory, bytes
};
// Adds --max-frames N and --max-memory SIZE (with k, M, G suffixes, powers of 1024).
void AddDecodeLimitOptions(CLI::App* app, DecodeLimitOptions* options);
// DecoderLimits with max_frames and max_output_bytes (the decoded positions, F x V x 3 floats)
// from the options; the other limits stay the library's.
DecoderLimits ToDecoderLimits(const DecodeLimitOptions& options);
// kLimitExceeded when the model the decoder would hold, (V + 3F) x r doubles (coefficients
// and basis), exceeds --max-memory: checked from the header before decoding, since
// DecoderLimits bounds it only loosely (4 x max_output_bytes + 1 GiB).
Status CheckModelMemory(const StreamInfo& info, const DecodeLimitOptions& options);
// A kLimitExceeded status gets " (raise --max-frames / --max-memory)" appended.
Status WithLimitHint(const Status& status);

// A minimal JSON writer: objects, arrays, strings (escaped), numbers (%.9g; non-finite as
// null) and booleans. Commas are inserted automatically. The output is always valid JSON and
// plain to print: keys and values may hold any bytes (NUL included), control characters
// (C0, DEL, C1) become \u00XX, bytes that are not well-formed UTF-8 become U+FFFD.
class Json {
 public:
  Json& BeginObject(const char* key = nullptr);
  Json& EndObject();
  Json& BeginArray(const char* key = nullptr);
  Json& EndArray();
  Json& String(const char* key, const std::string& value);
  Json& String(const std::string& key, const std::string& value);  // key may hold NUL
  Json& Number(const char* key, double value);
  Json& Integer(const char* key, uint64_t value);
  Json& Bool(const char* key, bool value);
  // Array elements.
  Json& String(const std::string& value) { return String(nullptr, value); }
  Json& Number(double value) { return Number(nullptr, value); }
  const std::string& str() const { return out_; }

 private:
  void Prefix(const char* key);
  void Prefix(const std::string& key);
  static void Escape(const std::string& s, std::string* out);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
};

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_COMMON_H_
