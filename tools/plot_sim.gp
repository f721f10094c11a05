# Figures of one cassie-run log: gnuplot -c tools/plot_sim.gp build/sim/hold_standing
# (the directory arrives as the string ARG1, never as gnuplot code: cassie-run runs gnuplot with
# an argument vector, no shell; `gnuplot -e "dir='...'" tools/plot_sim.gp` also works by hand)
#   dir/pelvis_height.png   true pelvis height (and the 0.5 m fall threshold)
#   dir/grf.png             vertical GRF per foot, true contact shaded
#   dir/mode.png            supervisor mode over time
# Columns are read by name from the header row (docs/simulation.md).
if (ARGC >= 1) dir = ARG1
if (!exists("dir")) dir = "."
log = dir."/log.csv"
set datafile separator comma
set datafile columnheaders
set terminal pngcairo size 900,420 font "sans,10" noenhanced
set grid
set key top right
set xlabel "time [s]"

set output dir."/pelvis_height.png"
set title "pelvis height (true, world z)"
set ylabel "height [m]"
plot log using "time_s":"pelvis_p_WB_z_m" with lines lw 2 lc rgb "#1f77b4" title "pelvis z", \
     0.5 with lines dt 2 lc rgb "#d62728" title "fall threshold 0.5 m"

set output dir."/grf.png"
set multiplot layout 2,1 title "vertical ground reaction force (true, MuJoCo contacts); shaded: true contact"
set ylabel "F_z [N]"
stats log using "grf_left_z_N" nooutput name "L"
stats log using "grf_right_z_N" nooutput name "R"
top = (L_max > R_max ? L_max : R_max)
top = (top > 10 ? 1.05 * top : 10)
set yrange [0:top]
set title "left foot"
plot log using "time_s":(column("contact_left") * top) with filledcurves y1=0 fs transparent solid 0.2 noborder lc rgb "#2ca02c" title "contact", \
     log using "time_s":"grf_left_z_N" with lines lw 1.5 lc rgb "#1f77b4" title "left F_z"
set title "right foot"
plot log using "time_s":(column("contact_right") * top) with filledcurves y1=0 fs transparent solid 0.2 noborder lc rgb "#2ca02c" title "contact", \
     log using "time_s":"grf_right_z_N" with lines lw 1.5 lc rgb "#ff7f0e" title "right F_z"
unset multiplot
set yrange [*:*]

set output dir."/mode.png"
set title "supervisor mode"
set ylabel ""
set yrange [-1.5:3.5]
set ytics ("none" -1, "STARTUP" 0, "RUN" 1, "DAMPING" 2, "FAULT_STOP" 3)
plot log using "time_s":"fw_mode" with steps lw 2 lc rgb "#9467bd" title "mode", \
     log using "time_s":(column("frame_delivered") > 0 ? 1/0 : -0.5) with points pt 7 ps 0.4 lc rgb "#d62728" title "frame lost", \
     log using "time_s":(column("fault_bits") > 0 ? 3.3 : 1/0) with points pt 7 ps 0.3 lc rgb "#ff7f0e" title "scenario fault active"
set output
