# Figure 4. Range L(θ0) by formulas (4)-(6) -- written by midair; edit and run `gnuplot fig4.gp` to restyle.
# Data: fig4.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig4.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 4. Range L(θ0) by formulas (4)-(6)"
set xlabel "launch angle θ0, degrees"
set ylabel "range L, m"
set xrange [0:90]
set yrange [0:*]
plot "fig4.dat" index 0 with lines lw 2.5 lc rgb 'black' title "baseball, V0 = 55 m/s", \
     "fig4.dat" index 1 with lines lw 2.5 lc rgb '#1a9a3a' title "tennis, V0 = 70 m/s", \
     "fig4.dat" index 2 with lines lw 2.5 lc rgb '#d01010' title "shuttlecock ×10, V0 = 80 m/s", \
     "fig4.dat" index 3 with points pt 7 ps 1.5 lc rgb '#1f5fbf' title "two angles for L = 60 m", \
     60 with lines lw 1.5 lc rgb '#555555' title "L = 60 m"
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig4.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 4. Range L(θ0) by formulas (4)-(6)"
set xlabel "launch angle θ0, degrees"
set ylabel "range L, m"
set xrange [0:90]
set yrange [0:*]
plot "fig4.dat" index 0 with lines lw 2.5 lc rgb 'black' title "baseball, V0 = 55 m/s", \
     "fig4.dat" index 1 with lines lw 2.5 lc rgb '#1a9a3a' title "tennis, V0 = 70 m/s", \
     "fig4.dat" index 2 with lines lw 2.5 lc rgb '#d01010' title "shuttlecock ×10, V0 = 80 m/s", \
     "fig4.dat" index 3 with points pt 7 ps 1.5 lc rgb '#1f5fbf' title "two angles for L = 60 m", \
     60 with lines lw 1.5 lc rgb '#555555' title "L = 60 m"
unset output
