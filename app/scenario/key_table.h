#pragma once
// The documentation of declared keys, generated from their declarations (contact_law.h), so that
// a default or a range is written in one place. scenarios/README.md carries this text between
// markers; a test keeps the two equal (`orehold keys` prints it).
#include <string>

namespace oh {

/// The [contact] keys as a Markdown table: key, default, allowed, used by, meaning.
std::string contactKeyTable();

} // namespace oh
