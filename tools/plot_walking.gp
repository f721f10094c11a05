# The paper's Figs. 5 and 6 from the walking scenario's log (make figures; also run by make sim):
#   gnuplot -c tools/plot_walking.gp build/sim/walking   (the directory is the string ARG1, never code)
#   fig5_grf.png   vertical leg forces (true), shaded by the firmware's contact classification (75 N /
#                  5 ms): left only, right only, and double support (both) in its own colour
#   fig6_com.png   p̄_com relative to the stance foot (x, z) and its x rate: simulation vs the
#                  controller's desired outputs (the plan's Bézier + motion transition + regulator),
#                  3 s of stepping
# Figs. 4, 7 and 8 compare a fixed gait with its plan's nodes: they come from make sim's stepping-in-
# place fidelity runs (tools/plot_fidelity.gp, build/sim/fidelity/), where the plan is one table;
# while walking, the controller's gait is interpolated across the library between its grid points.
# Columns by name (docs/simulation.md: walk_* are the controller's, stance frame).
if (ARGC >= 1) dir = ARG1
if (!exists("dir")) dir = "build/sim/walking"
log = dir."/log.csv"
set datafile separator comma
set datafile columnheaders
set terminal pngcairo size 900,520 font "sans,10" noenhanced
set grid
set key top right
set xlabel "time [s]"
stepping(c) = (column("walk_mode") == 2 ? c : NaN)
ds = "(column(\"walk_mode\") == 2 && column(\"walk_domain\") == 0)"

set output dir."/fig5_grf.png"
stats log using "grf_left_z_N" nooutput name "L"
stats log using "grf_right_z_N" nooutput name "R"
top = (L_max > R_max ? L_max : R_max)
top = (top > 10 ? 1.05 * top : 10)
set yrange [0:top]
set ylabel "F_z [N]"
# The classifier's contact (as the paper's Fig. 5): red left only, blue right only, green both.
left_only = "(column(\"fw_contact_left\") == 1 && column(\"fw_contact_right\") == 0)"
right_only = "(column(\"fw_contact_left\") == 0 && column(\"fw_contact_right\") == 1)"
both = "(column(\"fw_contact_left\") == 1 && column(\"fw_contact_right\") == 1)"
set multiplot layout 2,1 title "Fig. 5: vertical leg forces (true); shaded: the firmware's contact classification (red left, blue right, green double support)"
do for [leg in "left right"] {
  set title leg." leg"
  plot log using "time_s":(@left_only * top) with filledcurves y1=0 fs transparent solid 0.15 noborder lc rgb "#d62728" title "left contact", \
       log using "time_s":(@right_only * top) with filledcurves y1=0 fs transparent solid 0.15 noborder lc rgb "#1f77b4" title "right contact", \
       log using "time_s":(@both * top) with filledcurves y1=0 fs transparent solid 0.3 noborder lc rgb "#2ca02c" title "double support", \
       log using "time_s":"grf_".leg."_z_N" with lines lw 1.5 lc rgb (leg eq "left" ? "#d62728" : "#1f77b4") title "F_z ".leg
}
unset multiplot
set autoscale y

set output dir."/fig6_com.png"
# 3 s of stepping from 2 s after its start (a fall at the end of a run would otherwise set the scale).
stats log using (column("walk_mode") == 2 ? column("time_s") : NaN) nooutput name "STEP"
if (STEP_records > 0) { set xrange [STEP_min + 2:STEP_min + 5] }
set multiplot layout 3,1 title "Fig. 6: p̄_com − p_stance, simulation (solid) vs desired = plan + transition + regulator (dashed), stance frame"
set title "x"
set ylabel "[m]"
plot log using "time_s":(stepping(column("walk_y0"))) with lines lw 1.5 title "sim", \
     log using "time_s":(stepping(column("walk_yd0"))) with lines dt 2 lw 1.5 title "desired"
set title "z: undeflected leg (the outputs' definition) and the real, deflected one (truth)"
plot log using "time_s":(stepping(column("walk_y2"))) with lines lw 1.5 title "sim, undeflected", \
     log using "time_s":(stepping(column("walk_stance") == 0 ? column("true_left_com_bar_above_foot_m") : column("true_right_com_bar_above_foot_m"))) with lines lw 1 title "sim, real leg", \
     log using "time_s":(stepping(column("walk_yd2"))) with lines dt 2 lw 1.5 title "desired"
set title "x rate"
set ylabel "[m/s]"
plot log using "time_s":(stepping(column("walk_dy0"))) with lines lw 1 title "sim", \
     log using "time_s":(stepping(column("walk_dyd0"))) with lines dt 2 lw 1.5 title "desired"
unset multiplot
set autoscale x
