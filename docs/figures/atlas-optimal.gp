# The optimal angle and the maximum range against the exact solution -- written by midair; edit and run `gnuplot atlas-optimal.gp` to restyle.
# Data: atlas-optimal.dat (one block per curve, see its # index lines).

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "atlas-optimal.png"
set multiplot layout 1,2 title "The optimal angle and the maximum range against the exact solution"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "optimal angle: approximation - exact, deg"
set xlabel "p = k V_0^2"
set ylabel "Δθ_{opt}, deg"
set logscale x
set format x '10^{%L}'
set key bottom left box opaque
plot "atlas-optimal.dat" index 0 with lines lw 2 lc rgb '#d01010' title "analytic", \
     "atlas-optimal.dat" index 1 with lines lw 2 dt 2 lc rgb '#1a9a3a' title "chudinov2014"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "maximum range: error, %"
set xlabel "p = k V_0^2"
set ylabel "L_{max} error, %"
set logscale x
set format x '10^{%L}'
set key bottom left box opaque
plot "atlas-optimal.dat" index 2 with lines lw 2 lc rgb '#d01010' title "analytic", \
     "atlas-optimal.dat" index 3 with lines lw 2 dt 2 lc rgb '#1a9a3a' title "chudinov2014"
unset multiplot
unset output

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "atlas-optimal.svg"
set multiplot layout 1,2 title "The optimal angle and the maximum range against the exact solution"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "optimal angle: approximation - exact, deg"
set xlabel "p = k V_0^2"
set ylabel "Δθ_{opt}, deg"
set logscale x
set format x '10^{%L}'
set key bottom left box opaque
plot "atlas-optimal.dat" index 0 with lines lw 2 lc rgb '#d01010' title "analytic", \
     "atlas-optimal.dat" index 1 with lines lw 2 dt 2 lc rgb '#1a9a3a' title "chudinov2014"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "maximum range: error, %"
set xlabel "p = k V_0^2"
set ylabel "L_{max} error, %"
set logscale x
set format x '10^{%L}'
set key bottom left box opaque
plot "atlas-optimal.dat" index 2 with lines lw 2 lc rgb '#d01010' title "analytic", \
     "atlas-optimal.dat" index 3 with lines lw 2 dt 2 lc rgb '#1a9a3a' title "chudinov2014"
unset multiplot
unset output
