#!/usr/bin/env bash
# rviz screenshot of the robot mid-route: sim.launch (with rviz) under Xvfb, a goal from the
# alley to the kitchen on move_base_simple/goal (rviz's 2D Nav Goal topic), and a screenshot
# of the whole screen with imagemagick's `import` WAIT seconds later, showing the global and
# local plans, the particle cloud, the laser and Pepper. Exit 0 when the screenshot exists
# and the robot has left its start pose.
#   test/rviz_nav_shot.sh OUT.png [WAIT]      (default WAIT 14 s; 2 s before the shot a
#   2D Pose Estimate at the true pose, 0.4 m of doubt, spreads the particle cloud visibly)
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd -P)"
OUT="${1:?usage: rviz_nav_shot.sh OUT.png [WAIT]}"
WAIT="${2:-14}"
# shellcheck source=headless_rviz.sh
source "$HERE/headless_rviz.sh"
headless_rviz_init rviz_nav_shot rostopic
cat > "$WORK/inner.sh" <<INNER
#!/usr/bin/env bash
set -u
roslaunch -p $PORT considerate sim.launch rviz:=true > "$WORK/launch.log" 2>&1 &
LAUNCH=\$!
status=1
for i in \$(seq 1 60); do
  sleep 1
  rostopic list 2>/dev/null | grep -q '^/move_base/status\$' && break
done
sleep 6   # rviz up, the localizer's first scans
rostopic pub -1 /move_base_simple/goal geometry_msgs/PoseStamped \
  '{header: {frame_id: map}, pose: {position: {x: 5.0, y: 1.6}, orientation: {z: -0.7071, w: 0.7071}}}' > /dev/null
sleep \$(( $WAIT - 2 ))
# an operator's 2D Pose Estimate at the true pose with some doubt, so the particle cloud
# is spread out enough to be seen next to the robot when the screenshot is taken
P=\$(timeout 5 rostopic echo -n 1 /base_pose_ground_truth/pose/pose 2>/dev/null | sed '/---/d')
/usr/bin/python3 - "\$P" <<'PY'
import sys, math, yaml, rospy
from geometry_msgs.msg import PoseWithCovarianceStamped
p = yaml.safe_load(sys.argv[1])
rospy.init_node("rviz_nav_shot_pose", anonymous=True)
pub = rospy.Publisher("/initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True)
m = PoseWithCovarianceStamped()
m.header.frame_id = "map"
m.pose.pose.position.x, m.pose.pose.position.y = p["position"]["x"], p["position"]["y"]
q = p["orientation"]
m.pose.pose.orientation.z, m.pose.pose.orientation.w = q["z"], q["w"]
m.pose.covariance = [0.0] * 36
m.pose.covariance[0] = m.pose.covariance[7] = 0.16
m.pose.covariance[35] = 0.1
rospy.sleep(1.0)
pub.publish(m)
rospy.sleep(0.3)
PY
import -window root "$WORK/shot.png" && status=0
timeout 5 rostopic echo -n 1 /base_pose_ground_truth/pose/pose/position > "$WORK/pose.txt" 2>/dev/null
kill -INT \$LAUNCH 2>/dev/null; wait \$LAUNCH 2>/dev/null
exit \$status
INNER
set +e
headless_rviz_run
status=$?
set -e
[ -f "$WORK/shot.png" ] && cp "$WORK/shot.png" "$OUT"
cat "$WORK/pose.txt" 2>/dev/null || true
if [ $status -ne 0 ] || ! grep -q "x:" "$WORK/pose.txt" || grep -q "x: 4.6$" "$WORK/pose.txt"; then
  echo "rviz_nav_shot: FAILED; roslaunch log tail:" >&2
  tail -20 "$WORK/launch.log" >&2 || true
  exit 1
fi
echo "rviz_nav_shot: screenshot $OUT"
