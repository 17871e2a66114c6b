# ardrone_emulator_node: the protocol emulator's own parameters. Load this file into the node's
# private namespace under `emulator` (launch/include/emulator.launch does), next to config/sim.yaml,
# which the emulator reads exactly as ardrone_sim_node does (world, mounts, motion, sensors,
# cameras, noise), except `speed` (always 1: the protocol's watchdogs run on the wall clock),
# `navdata_rate_hz` (the protocol's: 200 Hz full, 15 Hz demo) and `cmd_vel_timeout_s` (commands
# arrive as AT*PCMD; the com watchdog takes its place). Every key is optional. Unknown keys are
# reported as warnings. Protocol facts: docs/PROTOCOL.md.

# --- network (docs/PROTOCOL.md §1.1) ----------------------------------------------------------
bind_ip: "127.0.0.1"          # IPv4 address the drone's sockets bind to. Default "127.0.0.1".
navdata_port: 5554            # UDP: navdata trigger in, navdata out; 0 = ephemeral. Default 5554.
at_port: 5556                 # UDP: AT commands in; 0 = ephemeral. Default 5556.
video_port: 5555              # live stream; 0 = ephemeral. Default 5555. drone_model 2: TCP, PaVE + H.264;
                              # drone_model 1: UDP, UVLC pictures once a client sent the wake-up byte.
control_port: 5559            # TCP: configuration dump on AT*CTRL=4; 0 = ephemeral. Default 5559.

# --- watchdogs (docs/PROTOCOL.md §1.4) --------------------------------------------------------
com_watchdog_s: 0.05          # s without AT -> state bit 30, hover, navdata sequence restarts. [0.01, 1]. Default 0.05.
com_lost_timeout_s: 2         # s, initial general:com_watchdog: without AT this long -> bit 13 (COM_LOST)
                              # and com_lost_action. Integer in [1, 60]. Default 2.
com_lost_action: "land"       # "land" (the SDK's comment) or "hover" (2.x behaviour unverified). Default "land".

# --- navdata ------------------------------------------------------------------------------------
demo_subsampling: 13          # 5 ms steps per packet in demo and bootstrap mode (13 -> 15.4 Hz). [1, 200]. Default 13.

# --- video (docs/PROTOCOL.md §5) --------------------------------------------------------------
video_gop_frames: 30          # frames from one IDR to the next. [1, 300]. Default 30.
video_bitrate_kbps: 2000      # kbit/s, initial video:bitrate and video:max_bitrate. [100, 20000]. Default 2000.

# --- identity (configuration dump) --------------------------------------------------------------
firmware_version: ""          # general:num_version_soft; "" = the model's last release ("1.11.5" on an
                              # AR.Drone 1.0, drone_model 1; "2.4.8" on a 2.0). Default "".
drone_name: "ardrone_emulator"  # general:ardrone_name. Default "ardrone_emulator".

# --- consistency checks -------------------------------------------------------------------------
# camera_info YAMLs the driver is given for the emulated cameras (absolute, or relative to
# config_dir); the node warns at start-up when one does not describe the 640x360 stream of the
# simulated camera. "" = no check. Defaults "".
expected_bottom_calibration: ""
expected_front_calibration: ""

# --- pacing -------------------------------------------------------------------------------------
max_lag_s: 0.25               # s behind the wall clock before the model stops catching up. [0.02, 5]. Default 0.25.
