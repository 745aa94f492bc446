# Figure 5. Surface L(θ0, k) at V0 = 50 m/s and the plane L = 130 m -- written by midair; edit and run `gnuplot fig5.gp` to restyle.
# Data: fig5.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig5.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 5. Surface L(θ0, k) at V0 = 50 m/s and the plane L = 130 m"
set xlabel "θ0, degrees"
set ylabel "k, s^2/m^2"
set zlabel "L, m" rotate parallel
set view 60, 30
set pm3d depthorder
set palette rgb 33,13,10
unset colorbox
set ticslevel 0
splot "fig5.dat" index 0 with pm3d title "L(θ0, k), V0 = 50 m/s", \
     "fig5.dat" index 1 with lines lc rgb '#1f5fbf' title "plane L = 130 m", \
     "fig5.dat" index 2 with lines lw 4 lc rgb 'black' title "intersection"
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig5.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 5. Surface L(θ0, k) at V0 = 50 m/s and the plane L = 130 m"
set xlabel "θ0, degrees"
set ylabel "k, s^2/m^2"
set zlabel "L, m" rotate parallel
set view 60, 30
set pm3d depthorder
set palette rgb 33,13,10
unset colorbox
set ticslevel 0
splot "fig5.dat" index 0 with pm3d title "L(θ0, k), V0 = 50 m/s", \
     "fig5.dat" index 1 with lines lc rgb '#1f5fbf' title "plane L = 130 m", \
     "fig5.dat" index 2 with lines lw 4 lc rgb 'black' title "intersection"
unset output
