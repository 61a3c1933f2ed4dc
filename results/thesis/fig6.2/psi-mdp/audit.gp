set terminal svg noenhanced size 1000,420
set output 'audit.svg'
set multiplot layout 1,2
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.7
set key above
set ylabel 'decisions'
set xtics rotate by -35
set yrange [0:*]
set title 'by strategy'
plot 'audit-by-strategy.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
set title 'by local decision taken'
plot 'audit-by-local.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
unset multiplot
set terminal pngcairo noenhanced size 1000,420
set output 'audit.png'
set multiplot layout 1,2
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.7
set key above
set ylabel 'decisions'
set xtics rotate by -35
set yrange [0:*]
set title 'by strategy'
plot 'audit-by-strategy.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
set title 'by local decision taken'
plot 'audit-by-local.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
unset multiplot
