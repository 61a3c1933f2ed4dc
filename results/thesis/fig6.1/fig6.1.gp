set terminal svg noenhanced size 1000,420
set output 'fig6.1.svg'
set datafile separator ','
set key above
set logscale y
set yrange [0.8:*]
set xlabel 'minute of play'
set ylabel 'events per minute (log)'
set title 'Errors and exceptions over 330 minutes (both teams)'
plot 'per-minute.csv' using 1:2 with impulses lc rgb '#9e9e9e' title 'fault reports', '' using 1:3 with points pt 7 ps 0.6 lc rgb '#c62828' title 'exceptions', '' using 1:5 with points pt 5 ps 0.5 lc rgb '#1565c0' title 'layer restarts', '' using 1:6 with points pt 9 ps 1.2 lc rgb '#000000' title 'stack restarts'
set terminal pngcairo noenhanced size 1000,420
set output 'fig6.1.png'
set datafile separator ','
set key above
set logscale y
set yrange [0.8:*]
set xlabel 'minute of play'
set ylabel 'events per minute (log)'
set title 'Errors and exceptions over 330 minutes (both teams)'
plot 'per-minute.csv' using 1:2 with impulses lc rgb '#9e9e9e' title 'fault reports', '' using 1:3 with points pt 7 ps 0.6 lc rgb '#c62828' title 'exceptions', '' using 1:5 with points pt 5 ps 0.5 lc rgb '#1565c0' title 'layer restarts', '' using 1:6 with points pt 9 ps 1.2 lc rgb '#000000' title 'stack restarts'
