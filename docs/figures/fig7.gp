# Figure 7. Nomogram (L_{max}, θ0^{opt}), k0 = 0.000625 s^2/m^2, V0 = 10, 20, ..., 80 m/s -- written by midair; edit and run `gnuplot fig7.gp` to restyle.
# Data: fig7.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig7.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 7. Nomogram (L_{max}, θ0^{opt}), k0 = 0.000625 s^2/m^2, V0 = 10, 20, ..., 80 m/s"
set xlabel "maximum range L_{max}, m"
set ylabel "optimal angle θ0^{opt}, degrees"
set key outside right top font ',11'
plot "fig7.dat" index 0 with linespoints pt 7 ps 0.8 lw 1.5 title "0: k = 1 k0", \
     "fig7.dat" index 1 with linespoints pt 7 ps 0.8 lw 1.5 title "1: k = 1.5 k0", \
     "fig7.dat" index 2 with linespoints pt 7 ps 0.8 lw 1.5 title "2: k = 2 k0", \
     "fig7.dat" index 3 with linespoints pt 7 ps 0.8 lw 1.5 title "3: k = 3 k0", \
     "fig7.dat" index 4 with linespoints pt 7 ps 0.8 lw 1.5 title "4: k = 4 k0", \
     "fig7.dat" index 5 with linespoints pt 7 ps 0.8 lw 1.5 title "5: k = 6 k0", \
     "fig7.dat" index 6 with linespoints pt 7 ps 0.8 lw 1.5 title "6: k = 10 k0", \
     "fig7.dat" index 7 with points pt 5 ps 2 lc rgb 'black' title "A: V0 = 55 m/s, k = 0.0015 (86.6 m, 35.4°)"
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig7.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 7. Nomogram (L_{max}, θ0^{opt}), k0 = 0.000625 s^2/m^2, V0 = 10, 20, ..., 80 m/s"
set xlabel "maximum range L_{max}, m"
set ylabel "optimal angle θ0^{opt}, degrees"
set key outside right top font ',11'
plot "fig7.dat" index 0 with linespoints pt 7 ps 0.8 lw 1.5 title "0: k = 1 k0", \
     "fig7.dat" index 1 with linespoints pt 7 ps 0.8 lw 1.5 title "1: k = 1.5 k0", \
     "fig7.dat" index 2 with linespoints pt 7 ps 0.8 lw 1.5 title "2: k = 2 k0", \
     "fig7.dat" index 3 with linespoints pt 7 ps 0.8 lw 1.5 title "3: k = 3 k0", \
     "fig7.dat" index 4 with linespoints pt 7 ps 0.8 lw 1.5 title "4: k = 4 k0", \
     "fig7.dat" index 5 with linespoints pt 7 ps 0.8 lw 1.5 title "5: k = 6 k0", \
     "fig7.dat" index 6 with linespoints pt 7 ps 0.8 lw 1.5 title "6: k = 10 k0", \
     "fig7.dat" index 7 with points pt 5 ps 2 lc rgb 'black' title "A: V0 = 55 m/s, k = 0.0015 (86.6 m, 35.4°)"
unset output
