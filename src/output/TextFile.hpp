#pragma once
// A text output file (CSV) that is never left half-written: the content goes to "<path>.tmp-<pid>" and is
// renamed over <path> only when complete (parent folders are created), like Hdf5File.
#include <string>

namespace monotower {

/// Writes `content` to `path` atomically; throws InputError (naming `option`, e.g. "-o") when the file
/// cannot be written.
void write_text_atomically(const std::string& path, const std::string& content, const std::string& option);

}  // namespace monotower
