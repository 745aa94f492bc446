# Figure 6. Shuttlecock at 45° and its vertical asymptote -- written by midair; edit and run `gnuplot fig6.gp` to restyle.
# Data: fig6.dat (one block per curve, see its # index lines).

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "fig6.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 6. Shuttlecock at 45° and its vertical asymptote"
set xlabel "distance x, m"
set ylabel "height y, m"
set arrow 1 from 12.97017983, graph 0 to 12.97017983, graph 1 nohead lw 2 lc rgb '#d01010'
set label 1 "x_{as} = 12.97 m (7)" at 12.97017983, graph 0.5 right offset -0.5,0 tc rgb '#d01010'
set yrange [0:*]
set xrange [0:*]
set key top left
plot "fig6.dat" index 0 with lines lw 2.5 lc rgb 'black' title "exact (numerical)", \
     "fig6.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "formulas (5)"
unset output

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "fig6.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Figure 6. Shuttlecock at 45° and its vertical asymptote"
set xlabel "distance x, m"
set ylabel "height y, m"
set arrow 1 from 12.97017983, graph 0 to 12.97017983, graph 1 nohead lw 2 lc rgb '#d01010'
set label 1 "x_{as} = 12.97 m (7)" at 12.97017983, graph 0.5 right offset -0.5,0 tc rgb '#d01010'
set yrange [0:*]
set xrange [0:*]
set key top left
plot "fig6.dat" index 0 with lines lw 2.5 lc rgb 'black' title "exact (numerical)", \
     "fig6.dat" index 1 with lines lw 2.5 dt (1,3) lc rgb '#d01010' title "formulas (5)"
unset output
