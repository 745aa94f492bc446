# Figure 2. Trajectories y(x), exact (black) and formulas (4)-(8) (red dots), θ0 = 20°, 45°, 70° -- written by midair; edit and run `gnuplot fig2.gp` to restyle.
# Data: fig2.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig2.svg"
set multiplot layout 1,2 title "Figure 2. Trajectories y(x), exact (black) and formulas (4)-(8) (red dots), θ0 = 20°, 45°, 70°"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "baseball: V0 = 55 m/s, k = 0.000625 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig2.dat" index 0 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig2.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig2.dat" index 2 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig2.dat" index 3 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig2.dat" index 4 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig2.dat" index 5 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "tennis: V0 = 70 m/s, k = 0.002 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig2.dat" index 6 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig2.dat" index 7 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig2.dat" index 8 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig2.dat" index 9 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig2.dat" index 10 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig2.dat" index 11 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
unset multiplot
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig2.png"
set multiplot layout 1,2 title "Figure 2. Trajectories y(x), exact (black) and formulas (4)-(8) (red dots), θ0 = 20°, 45°, 70°"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "baseball: V0 = 55 m/s, k = 0.000625 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig2.dat" index 0 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig2.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig2.dat" index 2 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig2.dat" index 3 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig2.dat" index 4 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig2.dat" index 5 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "tennis: V0 = 70 m/s, k = 0.002 s^2/m^2"
set xlabel "distance x, m"
set ylabel "height y, m"
set yrange [0:*]
set offsets 0, 0, graph 0.45, 0
set key top right font ',11' samplen 2 spacing 0.9
plot "fig2.dat" index 6 with lines lw 2.5 lc rgb 'black' title "20° exact (numerical)", \
     "fig2.dat" index 7 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "20° formulas (5)", \
     "fig2.dat" index 8 with lines lw 2.5 lc rgb 'black' title "45° exact (numerical)", \
     "fig2.dat" index 9 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "45° formulas (5)", \
     "fig2.dat" index 10 with lines lw 2.5 lc rgb 'black' title "70° exact (numerical)", \
     "fig2.dat" index 11 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "70° formulas (5)"
unset multiplot
unset output
