set terminal svg size 800,700 noenhanced
set output 'learning-curve.svg'
set datafile separator ','
set multiplot layout 2,1; set xlabel 'update'; set ylabel 'td_error'; plot 'metrics.csv' using 1:6 with points pt 7 ps 0.3 title 'td_error', '' using 1:6 smooth bezier lw 2 title 'trend'; set xlabel 'training match'; set ylabel 'goals for - against'; plot 'matches.csv' using 1:(column(5)-column(6)) with impulses title 'goal difference', '' using 1:(column(5)-column(6)) smooth bezier lw 2 title 'trend'; unset multiplot
