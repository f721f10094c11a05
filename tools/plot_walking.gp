# The paper's figures from the walking scenario's log (make figures; also run by make sim):
#   gnuplot -c tools/plot_walking.gp build/sim/walking   (the directory is the string ARG1, never code)
#   fig5_grf.png           vertical leg forces (true), contact shaded, double support in its own colour
#   fig6_com.png           p̄_com relative to the stance foot (x, z) and its x rate: simulation vs plan
#   fig7_limit_cycles.png  right knee and hip pitch phase portraits over the stepping time
#   fig8_springs.png       stance shin-spring deflection (encoder) while stepping (the simple-model
#                          library plans none: rigid springs)
# Paper Fig. 4 (full vs simple gait on the compliant simulation) is not drawn yet (docs/walking.md).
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
set multiplot layout 2,1 title "Fig. 5: vertical leg forces (true); green contact, orange double support"
set title "left leg"
plot log using "time_s":(column("contact_left") * top) with filledcurves y1=0 fs transparent solid 0.15 noborder lc rgb "#2ca02c" title "contact", \
     log using "time_s":((column("walk_mode") == 2 && column("walk_domain") == 0) * top) with filledcurves y1=0 fs transparent solid 0.3 noborder lc rgb "#ff7f0e" title "double support", \
     log using "time_s":"grf_left_z_N" with lines lw 1.5 lc rgb "#1f77b4" title "F_z left"
set title "right leg"
plot log using "time_s":(column("contact_right") * top) with filledcurves y1=0 fs transparent solid 0.15 noborder lc rgb "#2ca02c" title "contact", \
     log using "time_s":((column("walk_mode") == 2 && column("walk_domain") == 0) * top) with filledcurves y1=0 fs transparent solid 0.3 noborder lc rgb "#ff7f0e" title "double support", \
     log using "time_s":"grf_right_z_N" with lines lw 1.5 lc rgb "#d62728" title "F_z right"
unset multiplot
set autoscale y

set output dir."/fig6_com.png"
set multiplot layout 3,1 title "Fig. 6: p̄_com − p_stance, simulation (solid) vs plan (dashed), stance frame"
set title "x"
set ylabel "[m]"
plot log using "time_s":(stepping(column("walk_y0"))) with lines lw 1.5 title "sim", \
     log using "time_s":(stepping(column("walk_yd0"))) with lines dt 2 lw 1.5 title "plan"
set title "z (undeflected leg)"
plot log using "time_s":(stepping(column("walk_y2"))) with lines lw 1.5 title "sim", \
     log using "time_s":(stepping(column("walk_yd2"))) with lines dt 2 lw 1.5 title "plan"
set title "x rate"
set ylabel "[m/s]"
plot log using "time_s":(stepping(column("walk_dy0"))) with lines lw 1 title "sim", \
     log using "time_s":(stepping(column("walk_dyd0"))) with lines dt 2 lw 1.5 title "plan"
unset multiplot

set output dir."/fig7_limit_cycles.png"
set multiplot layout 1,2 title "Fig. 7: limit cycles while stepping (right leg)"
set xlabel "angle [rad]"
set ylabel "rate [rad/s]"
set title "knee"
plot log using (stepping(column("drive_right_knee_q_rad"))):(stepping(column("drive_right_knee_dq_rad_s"))) with lines lw 1 notitle
set title "hip pitch"
plot log using (stepping(column("drive_right_hip_pitch_q_rad"))):(stepping(column("drive_right_hip_pitch_dq_rad_s"))) with lines lw 1 notitle
unset multiplot

set output dir."/fig8_springs.png"
set xlabel "time [s]"
set ylabel "deflection [rad]"
set title "Fig. 8: stance shin-spring deflection while stepping (plan: 0, simple-model library)"
plot log using "time_s":(stepping(column("walk_stance") == 0 ? column("joint_left_shin_q_rad") : column("joint_right_shin_q_rad"))) with lines lw 1.5 title "stance shin spring", \
     0 with lines dt 2 lc rgb "black" title "plan"
