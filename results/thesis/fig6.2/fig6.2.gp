set terminal svg noenhanced size 800,420
set output 'fig6.2.svg'
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.6
set key above
set ylabel 'decisions'
set yrange [0:*]
set title 'Decisions judged against every alternative (coulomb audit)'
plot 'fig6.2.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
set terminal pngcairo noenhanced size 800,420
set output 'fig6.2.png'
set style data histograms
set style histogram rowstacked
set style fill solid 0.85 border -1
set boxwidth 0.6
set key above
set ylabel 'decisions'
set yrange [0:*]
set title 'Decisions judged against every alternative (coulomb audit)'
plot 'fig6.2.dat' using 2:xtic(1) title 'best' lc rgb '#2e7d32', '' using 3 title 'acceptable' lc rgb '#f9a825', '' using 4 title 'poor' lc rgb '#c62828'
