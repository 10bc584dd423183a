#pragma once
// Checks of what ffmpeg left, before the video replaces anything (output/video_sink.hpp).
//  - ffmpeg can exit 0 after writing a truncated file (an MP4 without its index, the moov box,
//    on a nearly full disk), so its exit status alone does not make a video whole: the file is
//    read back by its container's own structure. MP4: top-level boxes that tile the file exactly,
//    with an ftyp first and a moov. WebM: an EBML header, then a Segment whose size (which
//    ffmpeg writes last, once all else is written) ends exactly at the file's end. GIF: "GIF8"
//    first and the trailer byte 0x3B last.
//  - ffmpeg's message: the line that names a system error (No space left on device, Broken pipe,
//    ...) rather than the summary it ends with ("Conversion failed!").
#include <string>
#include <string_view>

#include "output/video_format.hpp"

namespace cg::output {

// Empty when the regular file open on `fd` (for writing or reading) is a whole file of `kind`'s container; otherwise
// what is wrong with it ("an MP4 without its index (no moov box): truncated").
std::string incomplete_video(int fd, VideoKind kind);

// Of what ffmpeg printed (-loglevel error), the line that best says why it failed: the last one
// naming a system error, else the last line; empty for empty text.
std::string ffmpeg_reason(std::string_view text);

}  // namespace cg::output
