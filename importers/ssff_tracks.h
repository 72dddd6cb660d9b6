// importers/ssff_tracks.h: SSFF files as corpus tracks (one per column) and back.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "importers/emudb.h"
#include "importers/ssff.h"
#include "schema/track.h"

namespace prosodb::importers {

// One track per column of `file`, the bundle's `<bundle>.<fileExtension>`. A column that a
// track definition names (same file extension and columnName) takes the definition's name;
// any other column is named "<fileExtension>.<column>" so that nothing of the file is lost.
// settings records the file extension, the column's place, type and the file's byte order
// and header variables (JSON), for ssffFromTracks. bundleId is left 0.
std::vector<schema::Track> tracksFromSsff(const SsffFile& file,
                                          const std::string& fileExtension,
                                          const std::vector<EmuSsffTrackDef>& definitions);

// Reads `file` (readSsff) for the track definition `def` and returns tracksFromSsff of it with
// all `definitions`. kParse naming the file when it has no column def.columnName; readSsff's
// errors otherwise.
std::vector<schema::Track> readSsffTracks(const std::filesystem::path& file,
                                          const EmuSsffTrackDef& def,
                                          const std::vector<EmuSsffTrackDef>& definitions);

// Where a track is written in an emuDB: the file extension and column name it came from, or,
// for a track not imported from SSFF (an F0 computed by prosodb), its own name for both.
struct SsffPlace {
    std::string fileExtension;
    std::string column;
    int index = 0;  // Column position within the file.
};
SsffPlace ssffPlace(const schema::Track& track);

// One SSFF file from tracks that share a file extension, columns in their recorded order,
// with the first track's byte order and header variables. kInvalidArgument when there are
// no tracks or they differ in frame rate, start time or frame count.
SsffFile ssffFromTracks(const std::vector<const schema::Track*>& tracks);

}  // namespace prosodb::importers
