# analytic: |error| of the worst of L, x_a, H, T, t_a, theta_d (every approximation has them) against the exact solution, % -- written by midair; edit and run `gnuplot atlas-analytic-worst6.gp` to restyle.
# Data: atlas-analytic-worst6.dat (one block per curve, see its # index lines).

set terminal pngcairo size 1200,800 enhanced font 'Helvetica,14'
set output "atlas-analytic-worst6.png"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "analytic: |error| of the worst of L, x_a, H, T, t_a, theta_d (every approximation has them) against the exact solution, %"
set xlabel "p = k V_0^2"
set ylabel "θ_0, deg"
set zlabel "|error|, %" rotate parallel
set view map
set logscale x
set format x '10^{%L}'
set logscale cb
set cbrange [1e-3:30]
set format cb '%g'
set cblabel '|error|, %'
set palette defined (0 '#f7fbff', 1 '#9ecae1', 2 '#4292c6', 3 '#fdae6b', 4 '#e6550d', 5 '#7f2704')
set contour base
set cntrparam levels discrete 0.1, 1, 5, 10
set cntrlabel format '%g %%' onecolor start 25 interval 150
set pm3d map interpolate 1,1
set key top left opaque box
unset grid
set xrange [0.0001:10000]
set yrange [0.1:89.9]
set label 1 '' at 1.89063,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 2 '' at 1.89063,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 3 '' at 1.89063,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 4 'baseball' at 1.89063,70,1e3 offset 0.6,0.8 front
set label 5 '' at 9.8,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 6 '' at 9.8,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 7 '' at 9.8,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 8 'tennis' at 9.8,70,1e3 offset 0.6,0.8 front
set label 9 '' at 140.8,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 10 '' at 140.8,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 11 '' at 140.8,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 12 'shuttlecock' at 140.8,70,1e3 offset 0.6,0.8 front
set arrow 10 from 0.008959974377, graph 0, 1e3 to 0.008959974377, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 13 'shot-put 14 m/s' at 0.008959974377, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 11 from 0.03844560434, graph 0, 1e3 to 0.03844560434, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 14 'hammer 29 m/s' at 0.03844560434, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 12 from 0.1474243318, graph 0, 1e3 to 0.1474243318, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 15 'basketball 8 m/s' at 0.1474243318, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 13 from 1.241899325, graph 0, 1e3 to 1.241899325, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 16 'soccer 30 m/s' at 1.241899325, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 14 from 2.386196038, graph 0, 1e3 to 2.386196038, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 17 'golf 70 m/s' at 2.386196038, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 15 from 5.245700092, graph 0, 1e3 to 5.245700092, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 18 'tennis-itf 50 m/s' at 5.245700092, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 16 from 90.46871322, graph 0, 1e3 to 90.46871322, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 19 'shuttlecock-bwf 60 m/s' at 90.46871322, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
splot "atlas-analytic-worst6.dat" index 0 with pm3d title "", \
     "atlas-analytic-worst6.dat" index 1 with lines lw 1.5 lc rgb '#202020' nosurface title "|error| = 0.1, 1, 5, 10 %", \
     "atlas-analytic-worst6.dat" index 2 with labels font ',10' textcolor rgb 'black' nosurface title ""
unset output

set terminal svg size 900,600 dynamic enhanced font 'Helvetica,14' background rgb 'white'
set output "atlas-analytic-worst6.svg"
reset session
set encoding utf8
set grid lc rgb '#dddddd'
set key top right box opaque
set title "analytic: |error| of the worst of L, x_a, H, T, t_a, theta_d (every approximation has them) against the exact solution, %"
set xlabel "p = k V_0^2"
set ylabel "θ_0, deg"
set zlabel "|error|, %" rotate parallel
set view map
set logscale x
set format x '10^{%L}'
set logscale cb
set cbrange [1e-3:30]
set format cb '%g'
set cblabel '|error|, %'
set palette defined (0 '#f7fbff', 1 '#9ecae1', 2 '#4292c6', 3 '#fdae6b', 4 '#e6550d', 5 '#7f2704')
set contour base
set cntrparam levels discrete 0.1, 1, 5, 10
set cntrlabel format '%g %%' onecolor start 25 interval 150
set pm3d map interpolate 1,1
set key top left opaque box
unset grid
set xrange [0.0001:10000]
set yrange [0.1:89.9]
set label 1 '' at 1.89063,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 2 '' at 1.89063,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 3 '' at 1.89063,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 4 'baseball' at 1.89063,70,1e3 offset 0.6,0.8 front
set label 5 '' at 9.8,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 6 '' at 9.8,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 7 '' at 9.8,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 8 'tennis' at 9.8,70,1e3 offset 0.6,0.8 front
set label 9 '' at 140.8,20,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 10 '' at 140.8,45,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 11 '' at 140.8,70,1e3 point pt 7 ps 1 lc rgb 'black' front
set label 12 'shuttlecock' at 140.8,70,1e3 offset 0.6,0.8 front
set arrow 10 from 0.008959974377, graph 0, 1e3 to 0.008959974377, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 13 'shot-put 14 m/s' at 0.008959974377, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 11 from 0.03844560434, graph 0, 1e3 to 0.03844560434, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 14 'hammer 29 m/s' at 0.03844560434, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 12 from 0.1474243318, graph 0, 1e3 to 0.1474243318, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 15 'basketball 8 m/s' at 0.1474243318, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 13 from 1.241899325, graph 0, 1e3 to 1.241899325, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 16 'soccer 30 m/s' at 1.241899325, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 14 from 2.386196038, graph 0, 1e3 to 2.386196038, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 17 'golf 70 m/s' at 2.386196038, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 15 from 5.245700092, graph 0, 1e3 to 5.245700092, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 18 'tennis-itf 50 m/s' at 5.245700092, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
set arrow 16 from 90.46871322, graph 0, 1e3 to 90.46871322, graph 1, 1e3 nohead dt 3 lw 1.5 lc rgb '#202020' front
set label 19 'shuttlecock-bwf 60 m/s' at 90.46871322, graph 0.02, 1e3 rotate by 90 left offset -0.4,0 front font ',10'
splot "atlas-analytic-worst6.dat" index 0 with pm3d title "", \
     "atlas-analytic-worst6.dat" index 1 with lines lw 1.5 lc rgb '#202020' nosurface title "|error| = 0.1, 1, 5, 10 %", \
     "atlas-analytic-worst6.dat" index 2 with labels font ',10' textcolor rgb 'black' nosurface title ""
unset output
