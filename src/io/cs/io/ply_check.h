#pragma once
// A PLY file checked before assimp reads it. assimp 5.2's PLY reader trusts the file: it loops
// for ever on a header without "end_header", allocates what the counts claim, and reads past
// its buffers where the data ends early or a face names a vertex the file does not have.
// check_ply reads the header and walks every record (binary or ASCII) without keeping any, so
// such a file is refused with one line that says what is wrong, and assimp never sees it.
#include <filesystem>

#include "cs/io/read_policy.h"

namespace cs::io {

// Checks `file` as a PLY: its header (the first 64 KiB must hold "end_header"; known format,
// types and counts), whether the counts fit in the file and in policy.memory_budget (a simple
// estimate: 4 bytes per scalar value, 12 per list), and then every record: the data must not
// end early, ASCII values must be numbers, a vertex's x, y, z must be finite, a face's
// vertex_indices (or vertex_index) list must hold 0..1000 entries, each naming one of the
// file's vertices. Elements after the known ones and bytes after the last record are fine.
// Throws IoError ("file: problem") on the first fault. Records and vertices are numbered from
// 0, as they stand in the file: "face 1 names vertex 2000000, the file has 3". Does nothing
// for a file that does not begin with "ply"; throws IoError for one that cannot be opened.
// Memory does not grow with the file: it is read in 1 MiB chunks.
void check_ply(const std::filesystem::path& file, const ReadPolicy& policy);

}  // namespace cs::io
