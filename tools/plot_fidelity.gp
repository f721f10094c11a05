# The paper's Figs. 4, 7 and 8 from make sim's fidelity runs (stepping in place with the full-model
# and the simple-model gait library on the compliant simulation; docs/walking.md, "Fidelity"):
#   gnuplot -c tools/plot_fidelity.gp build/sim/fidelity   (the directory is the string ARG1, never code)
# reads DIR/{full,simple}/fidelity.csv, fidelity_steps.csv and plan_cycle.csv (written by
# build/host/cassie-fidelity) and writes
#   DIR/fig4_full_vs_simple.png  pelvis height, simulation vs plan, and double-support time per step
#                                (both feet in true contact), each gait side by side
#   DIR/fig7_limit_cycles.png    right knee and hip pitch: angle vs rate over the counted steps
#                                against the plan's nominal cycle (right leg as stance, then swing)
#   DIR/fig8_springs.png         stance knee (shin) and heel spring deflection vs the plan's
# Only the counted steps (fidelity.csv column counted = 1) are drawn, as the numbers use them.
if (ARGC >= 1) dir = ARG1
if (!exists("dir")) dir = "build/sim/fidelity"
set datafile separator comma
set datafile columnheaders
set terminal pngcairo size 1000,640 font "sans,10" noenhanced
set grid
set key top right
gaits = "full simple"
label(g) = (g eq "full" ? "full-model gait" : "simple-model gait")
counted(c) = (column("counted") == 1 ? c : NaN)
# The time window drawn in the time plots: the first 2 s of the counted steps.
stats dir."/full/fidelity.csv" using (column("counted") == 1 ? column("time_s") : NaN) nooutput name "TF"
stats dir."/simple/fidelity.csv" using (column("counted") == 1 ? column("time_s") : NaN) nooutput name "TS"
t_from(g) = (g eq "full" ? TF_min : TS_min)

set output dir."/fig4_full_vs_simple.png"
set multiplot layout 2,2 title "Fig. 4: full-model vs simple-model gait on the compliant simulation (stepping in place)"
# One pelvis-height scale for both gaits (their counted steps and plans).
stats dir."/full/fidelity.csv" using (column("counted") == 1 ? column("pelvis_z_m") : NaN) nooutput name "ZF"
stats dir."/simple/fidelity.csv" using (column("counted") == 1 ? column("pelvis_z_m") : NaN) nooutput name "ZS"
z_lo = (ZF_min < ZS_min ? ZF_min : ZS_min) - 0.01
z_hi = (ZF_max > ZS_max ? ZF_max : ZS_max)
z_hi = (z_hi > 0.96 ? z_hi : 0.96) + 0.01
set yrange [z_lo:z_hi]
set xlabel "time [s]"
set ylabel "pelvis height [m]"
do for [g in gaits] {
  f = dir."/".g."/fidelity.csv"
  set title label(g)." (2 s of the counted steps)"
  set xrange [t_from(g):t_from(g) + 2]
  plot f using "time_s":(counted(column("pelvis_z_m"))) with lines lw 1.5 lc rgb "#1f77b4" title "simulation", \
       f using "time_s":(counted(column("plan_pelvis_z_m"))) with lines dt 2 lw 1.5 lc rgb "black" title "plan", \
       f using "time_s":(column("counted") == 1 && column("double_support") == 1 ? z_lo + 0.004 : NaN) with points pt 5 ps 0.3 lc rgb "#2ca02c" title "both feet in contact"
}
set autoscale x
set yrange [0:0.25]
set xlabel "step"
set ylabel "double support [s]"
do for [g in gaits] {
  f = dir."/".g."/fidelity_steps.csv"
  set title label(g).": both feet in true contact per step"
  plot f using "step":(column("counted") == 1 ? column("double_support_s") : NaN) with linespoints lw 1.5 pt 7 lc rgb "#d62728" title "simulation", \
       f using "step":"plan_double_support_s" with lines dt 2 lw 1.5 lc rgb "black" title "plan"
}
unset multiplot
set autoscale

set output dir."/fig7_limit_cycles.png"
set multiplot layout 2,2 title "Fig. 7: limit cycles of the right knee and hip pitch while stepping in place (solid) vs the plan's nominal cycle (dashed)"
set xlabel "angle [rad]"
set ylabel "rate [rad/s]"
do for [g in gaits] {
  f = dir."/".g."/fidelity.csv"
  c = dir."/".g."/plan_cycle.csv"
  set title label(g).": right knee"
  plot f using (counted(column("right_knee_rad"))):(counted(column("right_knee_rate_rad_s"))) with lines lw 0.8 lc rgb "#1f77b4" title "simulation", \
       c using "right_knee_rad":"right_knee_rate_rad_s" with lines dt 2 lw 2 lc rgb "black" title "plan"
  set title label(g).": right hip pitch"
  plot f using (counted(column("right_hip_pitch_rad"))):(counted(column("right_hip_pitch_rate_rad_s"))) with lines lw 0.8 lc rgb "#1f77b4" title "simulation", \
       c using "right_hip_pitch_rad":"right_hip_pitch_rate_rad_s" with lines dt 2 lw 2 lc rgb "black" title "plan"
}
unset multiplot

set output dir."/fig8_springs.png"
set multiplot layout 2,2 title "Fig. 8: stance knee (shin) and heel spring deflection, simulation (solid) vs plan (dashed; the simple model plans none)"
set xlabel "time [s]"
set ylabel "deflection [rad]"
set yrange [-0.25:0.05]
do for [g in gaits] {
  f = dir."/".g."/fidelity.csv"
  set xrange [t_from(g):t_from(g) + 2]
  set title label(g).": stance knee (shin) spring"
  plot f using "time_s":(counted(column("stance_shin_rad"))) with lines lw 1.5 lc rgb "#1f77b4" title "simulation", \
       f using "time_s":(counted(column("plan_stance_shin_rad"))) with lines dt 2 lw 1.5 lc rgb "black" title "plan"
}
do for [g in gaits] {
  f = dir."/".g."/fidelity.csv"
  set xrange [t_from(g):t_from(g) + 2]
  set title label(g).": stance heel spring"
  plot f using "time_s":(counted(column("stance_heel_rad"))) with lines lw 1.5 lc rgb "#d62728" title "simulation", \
       f using "time_s":(counted(column("plan_stance_heel_rad"))) with lines dt 2 lw 1.5 lc rgb "black" title "plan"
}
unset multiplot
