#pragma once
// Reads a live source and prints what it yields as JSON lines, for people at a
// board and for scripts (the qemu tests). One object per line:
//   {"event":"start","source":"..."}
//   {"event":"frame","n":0,"t_us":123,"counts":[t,i,m,r,l]}
//   {"event":"lost","t_us":123}
//   {"event":"end","reason":"count|duration|idle|ended|stopped","frames":N,
//    "malformed":N,"resyncs":N,"losses":N}
#include <atomic>
#include <iosfwd>

#include "glovebridge/hal/glove_source.hpp"

namespace glovebridge::hal::inputs {

struct CaptureOptions {
  long count = 10;       // stop after this many frames (0 = no limit)
  long duration_ms = 0;  // stop after this long (0 = no limit)
  long idle_ms = 10000;  // give up after this long without a frame (0 = never)
  bool frames = true;    // print frame lines (false: only start/lost/end)
};

// Exit codes, also the process exit codes of `glovebridge-probe capture`.
enum CaptureExit : int {
  kCaptureOk = 0,     // count reached, or duration elapsed
  kCaptureIdle = 2,   // no frame for idle_ms
  kCaptureEnded = 3,  // a finite source ended before `count`
};

int capture_frames(GloveSource& source, const CaptureOptions& options, std::ostream& out,
                   const std::atomic<bool>* stop = nullptr);

}  // namespace glovebridge::hal::inputs
