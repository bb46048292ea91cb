// SPDX-License-Identifier: GPL-3.0-or-later
#include "planar_sections/errors.hpp"

namespace planar_sections {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::EmptyMesh: return "EMPTY_MESH";
    case ErrorCode::NonFinite: return "NON_FINITE";
    case ErrorCode::IndexOutOfRange: return "INDEX_OUT_OF_RANGE";
    case ErrorCode::InvalidPlane: return "INVALID_PLANE";
    case ErrorCode::InvalidArgument: return "INVALID_ARGUMENT";
    case ErrorCode::FileNotFound: return "FILE_NOT_FOUND";
    case ErrorCode::ParseError: return "PARSE_ERROR";
    case ErrorCode::UnsupportedFormat: return "UNSUPPORTED_FORMAT";
    case ErrorCode::Cancelled: return "CANCELLED";
  }
  return "UNKNOWN";
}

Error::Error(ErrorCode code, const std::string& message)
    : std::runtime_error(message), code_(code) {}

}  // namespace planar_sections
