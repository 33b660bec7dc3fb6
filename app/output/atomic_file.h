#pragma once
// Output files are written whole or not at all: the content goes to a temporary name next to the
// target, is flushed to disk, then rename() puts it in place (atomic within one file system), so
// a reader or a crash never sees half a file.
#include <functional>
#include <ostream>
#include <string>

#include "errors.h"

namespace oh {

/// dir/name.
std::string inDir(const std::string& dir, const std::string& name);

/// The name written to before the rename: path + ".tmp.<pid>".
std::string temporaryPath(const std::string& path);

/// Deletes what writes killed before their rename left in `dir` and its subfolders: files named
/// like temporaryPath()'s (NAME.tmp.DIGITS). Returns how many. Throws OutputError.
int removeTemporaries(const std::string& dir);

/// Writes content to path atomically. Throws OutputError.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Same, with `write` filling the stream (big files, or writers that stream themselves). If
/// `write` throws, nothing is left behind and the exception passes through.
void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

} // namespace oh
