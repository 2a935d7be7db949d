# Steep 7 deg glideslope: a case where the linear model and the JSBSim 737 are expected to
# disagree. The paper's level-flight linear model (b737_approach) is kept as the controller's
# reference; on the nonlinear airframe a 7 deg descent at 235.6 ft/s needs less than idle
# thrust (FACTS 5: -7 deg only trims with the speedbrake out), so the airspeed grows, the
# autothrottle sits at idle, the speedbrake deploys (15 % lift loss) and the elevator hits its
# surface and rate limits. `summary["nonlinear_findings"]` (harness/diagnostics.py) shows it.
# Start ON the 7 deg path at 600 ft: x = -600 / tan(7 deg) = -4886.6 ft (about 20 s of
# glideslope). The flare starts at 100 ft: from 50 ft neither plant can arrest the
# V tan(7 deg) = 28.9 ft/s sink (linear -23.7, JSBSim -26.3 ft/s at touchdown).
# Measured (PID, calm): linear lands at hdot -2.9 ft/s; JSBSim at -13.0 ft/s.
name: steep_7deg
description: PID, 7 deg glideslope from 600 ft, calm air, flare at 100 ft; linear vs JSBSim.
aircraft: b737_approach
plant: both
controller: {type: pid}
initial: {x_ft: -4886.6, h_ft: 600.0}
glideslope: {gamma_deg: 7.0}
flare: {h_f_ft: 100.0, hdot_td_fps: -2.5}
gusts: {model: none}
# Flare retard over 8 s (the plant default): see scenarios/jsbsim_fig4_pid_gust.yaml.
jsbsim: {speedbrake: auto, retard_time_s: 8.0}
