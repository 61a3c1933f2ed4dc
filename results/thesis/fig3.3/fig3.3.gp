set terminal svg noenhanced size 1000,800
set output 'fig3.3.svg'
reset
set style data histograms
set style histogram cluster gap 1
set style fill solid 0.85 border -1
set yrange [0:105]
set ylabel 'success (%)'
set xtics font ',9'
set key above
set multiplot layout 2,2
set title 'landmark dropout 0 %'
plot 'fig3.3.dat' index 0 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 0 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 0 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 0 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 10 %'
plot 'fig3.3.dat' index 1 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 1 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 1 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 1 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 30 %'
plot 'fig3.3.dat' index 2 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 2 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 2 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 2 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 50 %'
plot 'fig3.3.dat' index 3 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 3 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 3 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 3 using 5 title 'particle-filter' lc rgb '#2e7d32'
unset multiplot
set terminal pngcairo noenhanced size 1000,800
set output 'fig3.3.png'
reset
set style data histograms
set style histogram cluster gap 1
set style fill solid 0.85 border -1
set yrange [0:105]
set ylabel 'success (%)'
set xtics font ',9'
set key above
set multiplot layout 2,2
set title 'landmark dropout 0 %'
plot 'fig3.3.dat' index 0 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 0 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 0 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 0 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 10 %'
plot 'fig3.3.dat' index 1 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 1 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 1 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 1 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 30 %'
plot 'fig3.3.dat' index 2 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 2 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 2 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 2 using 5 title 'particle-filter' lc rgb '#2e7d32'
set title 'landmark dropout 50 %'
plot 'fig3.3.dat' index 3 using 2:xtic(1) title 'arpl' lc rgb '#1565c0', '' index 3 using 3 title 'two-flag' lc rgb '#ef6c00', '' index 3 using 4 title 'trilateration' lc rgb '#6a1b9a', '' index 3 using 5 title 'particle-filter' lc rgb '#2e7d32'
unset multiplot
