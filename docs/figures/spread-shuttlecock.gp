# Range: 20000 samples (analytic model) -- written by midair; edit and run `gnuplot spread-shuttlecock.gp` to restyle.
# Data: spread-shuttlecock.dat (one block per curve, see its # index lines).

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "spread-shuttlecock.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "Range: 20000 samples (analytic model)"
set xlabel "L, m"
set ylabel "samples per bin"
set boxwidth 0.004829208743
set yrange [0:*]
set offsets 0, 0, graph 0.3, 0
set arrow 1 from 12.57120647, graph 0 to 12.57120647, graph 1 nohead front lw 2 lc rgb '#d01010'
set label 1 'analytic L' at 12.57120647, graph 0.97 left offset 0.5,0 front tc rgb '#d01010'
set arrow 2 from 12.52443686, graph 0.90 to 12.61682074, graph 0.90 heads size screen 0.008,90 front lw 3 lc rgb '#204080'
set label 2 'inputs: +-1 sd' at 12.5706288, graph 0.93 center front tc rgb '#204080'
set arrow 3 from 12.54134865, graph 0 to 12.54134865, graph 1 nohead front lw 2 dt 2 lc rgb 'black'
set arrow 4 from 12.54134865, graph 0.82 to 12.57120647, graph 0.82 heads size screen 0.008,90 front lw 3 lc rgb '#d01010'
set label 3 'analytic: +0.24 % of L' at 12.55627756, graph 0.78 center front tc rgb '#d01010'
set label 4 'exact L' at 12.54134865, graph 0.97 right offset -0.5,0 front
plot "spread-shuttlecock.dat" index 0 with boxes fs solid 0.5 lc rgb '#4a78b5' title "Monte Carlo"
unset output
