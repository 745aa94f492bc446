# Figure 3. Shuttlecock trajectories y(x), exact (black) and formulas (red dots) -- written by midair; edit and run `gnuplot fig3.gp` to restyle.
# Data: fig3.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig3.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 3. Shuttlecock trajectories y(x), exact (black) and formulas (red dots) — shuttlecock: V0 = 80 m/s, k = 0.022 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig3.dat" index 0 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig3.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig3.dat" index 2 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig3.dat" index 3 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig3.dat" index 4 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig3.dat" index 5 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig3.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 3. Shuttlecock trajectories y(x), exact (black) and formulas (red dots) — shuttlecock: V0 = 80 m/s, k = 0.022 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig3.dat" index 0 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig3.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig3.dat" index 2 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig3.dat" index 3 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig3.dat" index 4 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig3.dat" index 5 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
unset output
