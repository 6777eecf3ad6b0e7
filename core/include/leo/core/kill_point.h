#pragma once
// Points where the process kills itself with SIGKILL when a test asks it to, as `kill -9`, the OOM
// killer or a lost node would, so that resuming is tested at exact places (after any frame, on a
// segment's checkpoint) instead of wherever a timer happens to land:
//   LEOSIM_KILL_AFTER_FRAMES=N     after this process's N-th simulated frame;
//   LEOSIM_KILL_AFTER_SEGMENTS=N   once its N-th checkpoint is on disk.
// Counts run over everything the process simulates (a dataset's sequences one after another). Unset,
// each point is one load of a counter. A value that is not a positive integer is an InputError.
namespace leo {

void killPointAfterFrame();
void killPointAfterSegment();

}  // namespace leo
