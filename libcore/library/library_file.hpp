// The motion-library file (section II-D's library of trims (24) and maneuvers (26-30)) on disk:
// the image of library_codec.hpp, written atomically and read header first.
#pragma once

#include <string>

#include "library/library_codec.hpp"
#include "library/motion_library.hpp"

namespace helix::library {

// Writes to a temporary file in the same folder, flushes it to disk, then renames it over
// `path`: an existing file is replaced whole or not at all. LibraryFileError ("<path>: ...")
// when the library is not valid or the file cannot be written.
void save_library(const MotionLibrary& library, const std::string& path);

// The library of the file at `path`; LibraryFileError ("<path>: ...") when it cannot be read or
// is not a sound library file.
MotionLibrary load_library(const std::string& path);

}  // namespace helix::library
