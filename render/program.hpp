// GL programs from GLSL sources, with an optional cache of linked programs on disk
// (GL_ARB_get_program_binary, core since GL 4.1). A process that draws one picture (`continuum render`)
// otherwise spends ~25 ms of its start in the GLSL compiler on llvmpipe; loading a cached binary takes ~1 ms.
//
// The cache is best effort: a binary is used only when it was stored by the same driver (vendor, renderer,
// version strings) for the same sources, and only if the driver accepts it; anything else (no file, another
// driver, a damaged or rejected file, an unwritable directory) falls back to compiling, and the fresh binary
// replaces the file. One file per program and key: DIR/program-NAME-KEY.bin, KEY a hash of driver and
// sources; the 4 most recently used of each program are kept, older ones deleted when a new one is written.
// Includes no GL header; the context must be current and glad loaded.
#pragma once

#include <string>

#include "core/result.hpp"

namespace continuum::render {

struct ProgramSource {
  const char* name = "";  ///< For messages and the cache file's name.
  const char* vertex = "";
  const char* fragment = "";
};

struct LinkedProgram {
  unsigned int id = 0;
  bool fromCache = false;  ///< Loaded from a cached binary rather than compiled.
};

/// Compiles and links `source` (or loads it from `cacheDir`, when not empty and the driver supports program
/// binaries). Fails with the compiler's or linker's log.
core::Result<LinkedProgram> linkProgram(const ProgramSource& source, const std::string& cacheDir);

/// Where Continuum keeps its cache: $XDG_CACHE_HOME/continuum, else $HOME/.cache/continuum; empty (no
/// cache) when neither variable is set or CONTINUUM_PROGRAM_CACHE=off.
std::string defaultProgramCacheDir();

}  // namespace continuum::render
