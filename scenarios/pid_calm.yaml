# PID baseline in calm air: the reference the gusty runs are compared with.
name: pid_calm
description: PID baseline, 2.75 deg glideslope, calm air.
controller: {type: pid}
gusts: {model: none}
