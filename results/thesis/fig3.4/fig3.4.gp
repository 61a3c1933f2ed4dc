set terminal svg noenhanced size 1000,440
set output 'fig3.4.svg'
reset
set style data histograms
set style histogram cluster gap 1
set style fill solid 0.85 border -1
set key above
set multiplot layout 1,2
set title 'world-model frames per second (one core)'
set logscale y
set yrange [1000:*]
set ylabel 'frames/s'
plot 'fig3.4.dat' using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 4 title 'two-flag' lc rgb '#ef6c00', '' using 6 title 'trilateration' lc rgb '#6a1b9a', '' using 8 title 'particle-filter' lc rgb '#2e7d32'
unset logscale y
set title 'decision-ready frames'
set ylabel '%'
set yrange [0:105]
set xlabel 'landmark dropout'
plot 'fig3.4.dat' using 3:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 5 title 'two-flag' lc rgb '#ef6c00', '' using 7 title 'trilateration' lc rgb '#6a1b9a', '' using 9 title 'particle-filter' lc rgb '#2e7d32'
unset multiplot
set terminal pngcairo noenhanced size 1000,440
set output 'fig3.4.png'
reset
set style data histograms
set style histogram cluster gap 1
set style fill solid 0.85 border -1
set key above
set multiplot layout 1,2
set title 'world-model frames per second (one core)'
set logscale y
set yrange [1000:*]
set ylabel 'frames/s'
plot 'fig3.4.dat' using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 4 title 'two-flag' lc rgb '#ef6c00', '' using 6 title 'trilateration' lc rgb '#6a1b9a', '' using 8 title 'particle-filter' lc rgb '#2e7d32'
unset logscale y
set title 'decision-ready frames'
set ylabel '%'
set yrange [0:105]
set xlabel 'landmark dropout'
plot 'fig3.4.dat' using 3:xtic(1) title 'arpl' lc rgb '#1565c0', '' using 5 title 'two-flag' lc rgb '#ef6c00', '' using 7 title 'trilateration' lc rgb '#6a1b9a', '' using 9 title 'particle-filter' lc rgb '#2e7d32'
unset multiplot
