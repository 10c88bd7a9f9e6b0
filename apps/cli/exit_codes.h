// SPDX-License-Identifier: Apache-2.0
// The exit-code table of the ddcodec command-line tools and the one mapping from
// ddc::StatusCode to it (docs/ERRORS.md lists both; a test reads that table), with the
// "TOOL: error: MESSAGE" line every failure prints.
#ifndef DDC_APPS_CLI_EXIT_CODES_H_
#define DDC_APPS_CLI_EXIT_CODES_H_

#include <string>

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

}  // namespace ddc::cli

#endif  // DDC_APPS_CLI_EXIT_CODES_H_
