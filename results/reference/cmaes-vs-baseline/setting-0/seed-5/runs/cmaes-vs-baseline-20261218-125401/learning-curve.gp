set terminal svg size 800,450 noenhanced
set output 'learning-curve.svg'
set datafile separator ','
set key autotitle columnhead; set xlabel 'evaluation'; set ylabel 'mean start advantage'; plot 'metrics.csv' using 1:4 with points pt 7 ps 0.5, '' using 1:5 with lines lw 2
