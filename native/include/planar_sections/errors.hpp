// SPDX-License-Identifier: GPL-3.0-or-later
// Typed errors of the Planar Sections core. Every failure the core reports is an `Error` with a
// machine-readable `ErrorCode` and a sentence a user can act on.
#pragma once

#include <stdexcept>
#include <string>

namespace planar_sections {

enum class ErrorCode {
  EmptyMesh,          // no vertices or no triangles
  NonFinite,          // NaN or infinite coordinate
  IndexOutOfRange,    // a triangle refers to a vertex that does not exist
  InvalidPlane,       // zero or non-finite normal, in-plane axis parallel to the normal, ...
  InvalidArgument,    // an impossible parameter (non-positive thickness, count and spacing, ...)
  FileNotFound,       // a path that cannot be opened
  ParseError,         // a file that is not what its extension says
  UnsupportedFormat,  // an extension the readers do not know
  Cancelled,          // a long call stopped on request (Progress::cancel)
};

/// Upper-case name of a code, as the Python layer exposes it ("EMPTY_MESH", ...).
const char* error_code_name(ErrorCode code);

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message);
  ErrorCode code() const noexcept { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace planar_sections
