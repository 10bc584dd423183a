// `engine --headless --output NAME.mp4 | .webm | .gif`: one video of all the frames, encoded by
// ffmpeg as they are drawn. What a user relies on: the format the name asks for (checked with
// ffprobe), frames that decode to what the PNG frames show, no PNG files and no temporaries left,
// nothing at all on any failure (ffmpeg missing, ffmpeg failing, a signal), and a progress line
// only on a terminal.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "cg/image.hpp"
#include "cg/text.hpp"
#include "support/missing_tool.hpp"
#include "support/model_fixtures.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using cg::test::run_process;

// Mean absolute channel difference (0..255) of the two images' mean colours over `block` x
// `block` squares where either image draws something: what a video's 4:2:0 chroma and its
// compression blur at edges averages out; a model moved by a few pixels does not.
double blurred_difference(const cg::Image& a, const cg::Image& b, int block = 4) {
  if (a.width != b.width || a.height != b.height) return 255.0;
  double sum = 0;
  long blocks = 0;
  for (int by = 0; by + block <= a.height; by += block)
    for (int bx = 0; bx + block <= a.width; bx += block) {
      double ma[3] = {0, 0, 0}, mb[3] = {0, 0, 0};
      bool drawn = false;
      for (int y = by; y < by + block; ++y)
        for (int x = bx; x < bx + block; ++x)
          for (int c = 0; c < 3; ++c) {
            ma[c] += a.at(x, y)[c], mb[c] += b.at(x, y)[c];
            drawn = drawn || a.at(x, y)[c] > 12 || b.at(x, y)[c] > 12;
          }
      if (!drawn) continue;
      ++blocks;
      for (int c = 0; c < 3; ++c) sum += std::abs(ma[c] - mb[c]) / (block * block);
    }
  return blocks ? sum / (3.0 * static_cast<double>(blocks)) : 0.0;
}

bool have(const std::string& program) {
  return run_process({"/bin/sh", "-c", "command -v " + program + " >/dev/null"}).exit_code == 0;
}

class Video : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!have("ffmpeg") || !have("ffprobe"))
      CG_SKIP_MISSING("ffmpeg is not installed (scripts/install-deps.sh installs it)");
    dir_ = cg::test::scratch_dir("video_cli");
    cg::test::write_test_models(dir_);
    scene_ = cg::test::copy_golden_scene("animated", dir_);
  }
  cg::test::ProcessResult engine(std::vector<std::string> args, std::vector<std::string> env = {}) {
    return engine_on(scene_, std::move(args), std::move(env));
  }
  cg::test::ProcessResult engine_on(const std::string& scene, std::vector<std::string> args,
                                    std::vector<std::string> env = {}) {
    args.insert(args.begin(), {CG_ENGINE_EXE, scene, "--headless"});
    env.push_back("DISPLAY=");
    return run_process(args, dir_, env);
  }
  // A video already there from an earlier run, which a failed run must leave as it was.
  void write_old_video(const std::string& name) { std::ofstream(dir_ + "/" + name) << "the old video\n"; }
  std::string content(const std::string& name) { return cg::read_file(dir_ + "/" + name); }
  // ffprobe's "key=value" lines for the first video stream: codec, pixel format, size, frames.
  std::string probe(const std::string& file) {
    const auto r = run_process({"/usr/bin/env", "ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                                "-show_entries", "stream=codec_name,pix_fmt,width,height,nb_read_frames", "-of",
                                "default=noprint_wrappers=1", file},
                               dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.out;
  }
  // Frame `index` of a video, decoded by ffmpeg to PNG.
  cg::Image decoded_frame(const std::string& video, int index) {
    const std::string png = video + "-frame.png";
    const auto r = run_process({"/usr/bin/env", "ffmpeg", "-v", "error", "-i", video, "-vf",
                                "select=eq(n\\," + std::to_string(index) + ")", "-frames:v", "1", "-y", png},
                               dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    cg::Image image = cg::read_image(dir_ + "/" + png);
    fs::remove(dir_ + "/" + png);
    return image;
  }
  // What the folder holds besides the scene and the models written in SetUp.
  std::vector<std::string> new_files() {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      if (!before_.count(e.path().filename().string())) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  void remember_files() {
    for (const auto& e : fs::directory_iterator(dir_)) before_.insert(e.path().filename().string());
  }
  // A folder on PATH holding a stand-in `ffmpeg` shell script with `body`, and the usual tools.
  std::string fake_ffmpeg(const std::string& body) {
    const std::string bin = dir_ + "/fake-bin";
    fs::create_directories(bin);
    std::ofstream(bin + "/ffmpeg") << "#!/bin/sh\n" << body << "\n";
    fs::permissions(bin + "/ffmpeg", fs::perms::owner_all);
    return "PATH=" + bin + ":/usr/bin:/bin";
  }
  std::string dir_, scene_;
  std::set<std::string> before_;
};

TEST_F(Video, the_extension_chooses_h264_mp4_vp9_webm_or_gif) {
  remember_files();
  struct Expect {
    const char* name;
    const char* codec;
    const char* pix_fmt;
  };
  for (const Expect& e : {Expect{"out.mp4", "h264", "yuv420p"}, Expect{"out.webm", "vp9", "yuv420p"},
                          Expect{"OUT.GIF", "gif", "bgra"}}) {
    const auto r = engine({"--output", e.name, "--frames", "12", "--size", "96x64"});
    ASSERT_EQ(r.exit_code, 0) << e.name << ": " << r.err;
    EXPECT_NE(r.out.find(std::string("wrote ") + e.name + " ("), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("96x64, 12 frames at 25 fps, t=0..0.44 s"), std::string::npos) << r.out;
    const std::string p = probe(e.name);
    EXPECT_NE(p.find(std::string("codec_name=") + e.codec + "\n"), std::string::npos) << e.name << ":\n" << p;
    EXPECT_NE(p.find(std::string("pix_fmt=") + e.pix_fmt + "\n"), std::string::npos) << e.name << ":\n" << p;
    EXPECT_NE(p.find("width=96\nheight=64\n"), std::string::npos) << e.name << ":\n" << p;
    EXPECT_NE(p.find("nb_read_frames=12\n"), std::string::npos) << e.name << ":\n" << p;
  }
  // Only the three videos: no frame was ever written as a PNG, no temporary is left.
  EXPECT_EQ(new_files(), (std::vector<std::string>{"OUT.GIF", "out.mp4", "out.webm"}));
}

// A FIFO (a pipe to a player or an uploader) is written in place and stays a FIFO; the MP4 is
// fragmented, so the reader gets a video it can play without seeking.
TEST_F(Video, a_fifo_named_as_the_video_is_written_in_place) {
  const std::string script = "mkfifo pipe.mp4 && { cat pipe.mp4 > got.mp4 & } && DISPLAY= '" +
                             std::string(CG_ENGINE_EXE) + "' '" + scene_ +
                             "' --headless --output pipe.mp4 --frames 12 --size 96x64; status=$?; wait; exit $status";
  const auto r = run_process({"/bin/bash", "-c", script}, dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote pipe.mp4 (H.264 MP4 video, 96x64, 12 frames at 25 fps, t=0..0.44 s, written in place)"),
            std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_fifo(dir_ + "/pipe.mp4")) << "the FIFO was replaced";
  const std::string p = probe("got.mp4");
  EXPECT_NE(p.find("codec_name=h264\n"), std::string::npos) << p;
  EXPECT_NE(p.find("nb_read_frames=12\n"), std::string::npos) << p;
}

TEST_F(Video, into_a_fifo_what_ffmpeg_said_is_passed_on) {
  // A FIFO cannot be read back to check the video: ffmpeg's own words are all there is.
  const std::string path = fake_ffmpeg("cat >/dev/null; echo 'x' >&3; echo 'av_interleaved_write_frame(): Broken pipe' >&2; exit 0");
  const std::string script = "mkfifo pipe.mp4 && { cat pipe.mp4 > got.mp4 & } && DISPLAY= " + path + " '" +
                             std::string(CG_ENGINE_EXE) + "' '" + scene_ +
                             "' --headless --output pipe.mp4 --frames 3 --size 32x32; status=$?; wait; exit $status";
  const auto r = run_process({"/bin/bash", "-c", script}, dir_);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("engine: pipe.mp4: warning: ffmpeg said: av_interleaved_write_frame(): Broken pipe"),
            std::string::npos)
      << r.err;
}

TEST_F(Video, the_mp4_has_its_index_in_front_for_browsers) {
  ASSERT_EQ(engine({"--output", "web.mp4", "--frames", "5", "--size", "64x64"}).exit_code, 0);
  const std::string bytes = cg::read_file(dir_ + "/web.mp4");
  const auto moov = bytes.find("moov"), mdat = bytes.find("mdat");
  ASSERT_NE(moov, std::string::npos);
  EXPECT_LT(moov, mdat) << "the moov box must come before the media data (faststart)";
}

// Frame k of the video shows what the PNG frame k shows: the same time, in the same order, in
// close colours. Judged over 4x4 blocks (blurred_difference), as 4:2:0 chroma smears the edges
// of small saturated models. Measured (the animated scene at 320x240, frames 0, 5 and 11):
// H.264 at CRF 20 2.3-3.3, VP9 at CRF 32 1.8-2.7, the GIF's palette 0.2-0.3; the neighbouring
// frame 10-35 in every format.
constexpr double kMaxBlurredDifference = 5.0;

TEST_F(Video, frames_decode_to_what_the_png_frames_show) {
  ASSERT_EQ(engine({"--output", "f.png", "--frames", "12", "--size", "320x240"}).exit_code, 0);
  auto png = [&](int k) {
    char name[32];
    std::snprintf(name, sizeof name, "/f_%04d.png", k);
    return cg::read_image(dir_ + name);
  };
  for (const char* video : {"v.mp4", "v.webm", "v.gif"}) {
    ASSERT_EQ(engine({"--output", video, "--frames", "12", "--size", "320x240"}).exit_code, 0) << video;
    for (int k : {0, 5, 11}) {
      const cg::Image frame = decoded_frame(video, k);
      EXPECT_LE(blurred_difference(frame, png(k)), kMaxBlurredDifference) << video << " frame " << k;
      const int neighbour = k == 11 ? 10 : k + 1;  // and the bound tells frames apart
      EXPECT_GT(blurred_difference(frame, png(neighbour)), kMaxBlurredDifference) << video << " frame " << k;
    }
  }
}

TEST_F(Video, an_odd_size_is_padded_to_even_for_h264) {
  const auto r = engine({"--output", "odd.mp4", "--frames", "3", "--size", "95x63"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("95x63 padded to 96x64"), std::string::npos) << r.out;
  EXPECT_NE(probe("odd.mp4").find("width=96\nheight=64\n"), std::string::npos);
  ASSERT_EQ(engine({"--output", "odd.webm", "--frames", "3", "--size", "95x63"}).exit_code, 0);
  EXPECT_NE(probe("odd.webm").find("width=95\nheight=63\n"), std::string::npos);
}

TEST_F(Video, without_ffmpeg_one_clear_error_and_nothing_written) {
  remember_files();
  const std::string empty = dir_ + "/empty-bin";
  fs::create_directories(empty);
  const auto r = engine({"--output", "out.mp4", "--frames", "5"}, {"PATH=" + empty});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "engine: out.mp4: writing a video (H.264 MP4 video) needs the ffmpeg program, which is not on "
                   "the PATH; install it (scripts/install-deps.sh does), or write PNG frames (--output NAME.png)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(new_files(), std::vector<std::string>{"empty-bin"});
}

TEST_F(Video, ffmpeg_failing_midway_leaves_no_video_and_says_why) {
  const std::string path = fake_ffmpeg("head -c 100000 >/dev/null; echo 'fake-ffmpeg: No space left on device' >&2; exit 1");
  remember_files();
  const auto r = engine({"--output", "out.webm", "--frames", "40", "--size", "96x64"}, {path});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("engine: out.webm: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ffmpeg: fake-ffmpeg: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(new_files(), std::vector<std::string>{}) << "no video, no temporary";
}

TEST_F(Video, a_full_disk_is_named_though_ffmpeg_says_more_after_it) {
  // ffmpeg's last line is its summary; the reason came before it and was lost.
  const std::string path = fake_ffmpeg("cat >/dev/null; echo '[mp4 @ 0x5] Error writing trailer: No space left on device' >&2;"
                                       " echo 'Conversion failed!' >&2; exit 1");
  remember_files();
  const auto r = engine({"--output", "out.mp4", "--frames", "3", "--size", "32x32"}, {path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ffmpeg: [mp4 @ 0x5] Error writing trailer: No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(new_files(), std::vector<std::string>{});
}

TEST_F(Video, a_truncated_video_from_an_ffmpeg_that_exits_0_replaces_nothing) {
  // A nearly full disk: ffmpeg wrote its ftyp and part of its mdat, no moov, and exited 0.
  const std::string path = fake_ffmpeg("cat >/dev/null; printf '\\000\\000\\000\\020ftypisom\\000\\000\\000\\000"
                                       "\\000\\001\\000\\000mdat' >&3; exit 0");
  write_old_video("out.mp4");
  remember_files();
  const auto r = engine({"--output", "out.mp4", "--frames", "3", "--size", "32x32"}, {path});
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.err.find("out.mp4: the encoding failed after 3 frames: ffmpeg exited with success but wrote an MP4 "
                       "whose mdat box reaches past its end: truncated"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(content("out.mp4"), "the old video\n");
  EXPECT_EQ(new_files(), std::vector<std::string>{});
}

TEST_F(Video, ffmpeg_failing_at_the_end_leaves_no_video) {
  const std::string path = fake_ffmpeg("cat >/dev/null; echo 'fake-ffmpeg: Conversion failed!' >&2; exit 1");
  remember_files();
  const auto r = engine({"--output", "out.gif", "--frames", "4", "--size", "32x32"}, {path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("the encoding failed after 4 frames: ffmpeg: fake-ffmpeg: Conversion failed!"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(new_files(), std::vector<std::string>{});
}

TEST_F(Video, ffmpeg_killed_is_named_as_such) {
  const std::string path = fake_ffmpeg("kill -KILL $$");
  remember_files();
  const auto r = engine({"--output", "out.mp4", "--frames", "30", "--size", "96x64"}, {path});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("ffmpeg: killed by signal 9"), std::string::npos) << r.err;
  EXPECT_EQ(new_files(), std::vector<std::string>{});
}

TEST_F(Video, a_bad_scene_is_one_error_and_an_existing_video_stays_as_it_was) {
  std::ofstream(dir_ + "/missing-model.xml") << "<world>\n<group>\n<models><model file=\"nope.3d\"/></models>\n"
                                                "</group>\n</world>\n";
  std::ofstream(dir_ + "/broken.xml") << "<world>\n<group>\n";
  write_old_video("out.mp4");
  remember_files();
  for (const char* scene : {"missing-model.xml", "broken.xml"}) {
    const auto r = engine_on(scene, {"--output", "out.mp4", "--frames", "5", "--size", "64x64"});
    EXPECT_EQ(r.exit_code, 1) << scene;
    EXPECT_EQ(r.err.rfind(std::string("engine: ") + scene + ":", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(content("out.mp4"), "the old video\n") << scene;
    EXPECT_EQ(new_files(), std::vector<std::string>{}) << scene;
  }
}

// Whatever stops the encoding, a video already at the name is replaced only by a whole one.
TEST_F(Video, a_failed_encoding_leaves_an_existing_video_as_it_was) {
  write_old_video("out.mp4");
  write_old_video("out.gif");
  const std::string empty = dir_ + "/empty-bin";
  fs::create_directories(empty);
  const std::string failing = fake_ffmpeg("head -c 50000 >/dev/null; echo 'fake-ffmpeg: Invalid argument' >&2; exit 1");
  remember_files();
  const auto missing = engine({"--output", "out.mp4", "--frames", "5", "--size", "64x64"}, {"PATH=" + empty});
  EXPECT_EQ(missing.exit_code, 1);
  const auto failed = engine({"--output", "out.gif", "--frames", "20", "--size", "64x64"}, {failing});
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_NE(failed.err.find("ffmpeg: fake-ffmpeg: Invalid argument"), std::string::npos) << failed.err;
  EXPECT_EQ(content("out.mp4"), "the old video\n");
  EXPECT_EQ(content("out.gif"), "the old video\n");
  EXPECT_EQ(new_files(), std::vector<std::string>{});
  // And a whole one does replace it.
  ASSERT_EQ(engine({"--output", "out.mp4", "--frames", "5", "--size", "64x64"}).exit_code, 0);
  EXPECT_NE(probe("out.mp4").find("codec_name=h264\n"), std::string::npos);
}

// A signal in the middle of a long video: the engine ends as the signal says, no video and no
// temporary are left (the temporary's name is removed by OutputFile's handlers; ffmpeg, writing
// through a descriptor, never knew it), and a video already at the name is untouched. SIGTERM
// goes to the engine alone (as `kill PID` does: ffmpeg then sees its input end); SIGINT to the
// whole process group, ffmpeg too (as Ctrl-C on a terminal does).
TEST_F(Video, a_signal_midway_leaves_no_video_and_no_temporary) {
  struct Case {
    const char* signal;
    const char* target;  // the engine's pid, or its process group
    int status;
  };
  for (const Case& c : {Case{"TERM", "$pid", 128 + SIGTERM}, Case{"INT", "-$pid", 128 + SIGINT}}) {
    SCOPED_TRACE(c.signal);
    write_old_video("long.mp4");
    remember_files();
    // Waits (at most 20 s) for the temporary to appear and then 0.5 s of frames, signals, and
    // prints the engine's status once ffmpeg (in the engine's process group) is gone too.
    const std::string script = std::string("set -m\n") + CG_ENGINE_EXE + " " + scene_ +
                               " --headless --output long.mp4 --frames 100000 --size 320x240 &\n"
                               "pid=$!\n"
                               "i=0; until ls -A | grep -q tmp; do i=$((i+1)); [ $i -gt 400 ] && break; sleep 0.05; done\n"
                               "sleep 0.5\n"
                               "kill -" + c.signal + " -- " + c.target + "\n"
                               "wait $pid; status=$?\n"
                               "i=0; while pgrep -g $pid >/dev/null; do\n"
                               "  i=$((i+1)); [ $i -gt 200 ] && break; sleep 0.05; done\n"
                               "echo status=$status\n";
    const auto r = run_process({"/bin/bash", "-c", script}, dir_, {"DISPLAY="});
    EXPECT_NE(r.out.find("status=" + std::to_string(c.status) + "\n"), std::string::npos) << r.out << r.err;
    EXPECT_EQ(content("long.mp4"), "the old video\n");
    EXPECT_EQ(new_files(), std::vector<std::string>{}) << "no video, no temporary";
  }
}

// The progress line: on a terminal (script(1) gives the engine one) for a run longer than a
// second, with frames, frames/s and the time left, wiped before the result; never in a pipe.
TEST_F(Video, a_progress_line_on_a_terminal_and_none_in_a_pipe) {
  if (!have("script")) CG_SKIP_MISSING("script(1) is not installed");
  const std::string command = std::string(CG_ENGINE_EXE) + " " + scene_ +
                              " --headless --output long.mp4 --frames 1500 --size 320x240";
  const auto tty = run_process({"/usr/bin/env", "script", "-qefc", command, "/dev/null"}, dir_, {"DISPLAY="});
  ASSERT_EQ(tty.exit_code, 0) << tty.out << tty.err;
  EXPECT_NE(tty.out.find("\rframe "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find(" frames/s, "), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find(" left\033[K"), std::string::npos) << tty.out;
  EXPECT_NE(tty.out.find("\r\033[Kwrote long.mp4"), std::string::npos) << "wiped before the result:\n" << tty.out;
  const auto piped = engine({"--output", "long.mp4", "--frames", "1500", "--size", "320x240"});
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
  EXPECT_EQ(piped.out.find("frames/s"), std::string::npos) << piped.out;
}

}  // namespace
