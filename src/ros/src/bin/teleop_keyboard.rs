//! teleop_keyboard: drive Pepper from the terminal while mapping by hand (the alternative to
//! the explore node), over considerate_nav::teleop: keys in raw mode, geometry_msgs/Twist on
//! `cmd_vel` at 10 Hz while a key's motion holds, zero on `k`, space, Ctrl-C or after
//! `~timeout` (0.5 s) without a key (a robot must not drive on when the keyboard goes quiet).
//!
//!     rosrun considerate teleop_keyboard [_timeout:=0.5]
//!
//! Keys (printed at start): u i o / j k l / m , . ; J L sideways; q z faster / slower.
use considerate_nav::teleop::{Key, Teleop};
use considerate_nav::Twist;
use considerate_ros::nav_common::ros_twist;
use considerate_ros::node::{advertise, fail};
use considerate_ros::params::param_f64;
use considerate_ros::publish::SendLogged;
use rosrust_msg::geometry_msgs;
use std::io::Read;
use std::time::{Duration, Instant};

/// The terminal in raw mode (no echo, a key at a time, 0.1 s read timeout) until dropped.
struct RawTerminal(libc::termios);

impl RawTerminal {
    fn new() -> Option<RawTerminal> {
        // SAFETY: tcgetattr/tcsetattr on stdin with a termios the call fills in.
        unsafe {
            let mut t: libc::termios = std::mem::zeroed();
            if libc::tcgetattr(0, &mut t) != 0 {
                return None;
            }
            let saved = t;
            t.c_lflag &= !(libc::ICANON | libc::ECHO);
            t.c_cc[libc::VMIN] = 0;
            t.c_cc[libc::VTIME] = 1;
            (libc::tcsetattr(0, libc::TCSANOW, &t) == 0).then_some(RawTerminal(saved))
        }
    }
}

impl Drop for RawTerminal {
    fn drop(&mut self) {
        // SAFETY: restores the settings read in `new`.
        unsafe {
            libc::tcsetattr(0, libc::TCSANOW, &self.0);
        }
    }
}

const HELP: &str = "teleop_keyboard: u i o / j k l / m , .  drive and turn; J L sideways; k or space stop; q z faster/slower; Ctrl-C quits";

fn main() {
    let _registration = considerate_ros::node::init("teleop_keyboard");
    let timeout = Duration::from_secs_f64(param_f64("~timeout", 0.5).max(0.1));
    let cmd = advertise::<geometry_msgs::Twist>("cmd_vel", 1).unwrap_or_else(|e| fail(e));
    let Some(_raw) = RawTerminal::new() else {
        fail("teleop_keyboard: stdin is not a terminal (run it in its own terminal, not under roslaunch)")
    };
    println!("{HELP}");
    let mut teleop = Teleop::default();
    let (mut motion, mut last_key) = (Twist::default(), Instant::now());
    let mut stdin = std::io::stdin();
    while rosrust::is_ok() {
        let mut byte = [0u8; 1];
        if let Ok(1) = stdin.read(&mut byte) {
            last_key = Instant::now();
            match teleop.key(byte[0] as char) {
                Key::Drive(t) => motion = t,
                Key::Scale(f) => {
                    teleop.scale(f);
                    println!("speeds {:.2} m/s, {:.2} rad/s\r", teleop.linear, teleop.angular);
                }
                Key::Ignored if byte[0] == 3 => break,
                Key::Ignored => {}
            }
        }
        if last_key.elapsed() > timeout {
            motion = Twist::default();
        }
        cmd.send_logged(ros_twist(&motion));
    }
    cmd.send_logged(ros_twist(&Twist::default()));
}
