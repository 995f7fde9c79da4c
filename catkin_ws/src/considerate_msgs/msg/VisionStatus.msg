# Health and speed of the vision node, published after every frame and every few seconds.
Header header
bool seeing                 # false when models are missing or no valid frames arrive
string reason               # why not seeing (or the last skipped frame's reason); empty when fine
uint32 frames               # frames processed since start
uint32 skipped              # frames skipped (bad encoding, sizes, stale, missing camera_info)
float32 fps                 # processed frames per second, over the last 10 s
float32 stitch_ms           # last frame's stage times
float32 detect_ms
float32 keypoints_ms
float32 heuristics_ms
float32 total_ms
