set terminal svg size 900,500 noenhanced
set output 'learning-curves.svg'
set datafile separator ','
set key autotitle columnhead
set xlabel 'update'
set ylabel 'reward'
plot 'curve-setting-0.csv' using 1:3:4 with filledcurves fs transparent solid 0.2 title 'setting 0: range over seeds', 'curve-setting-0.csv' using 1:2 with lines lw 2 title 'setting 0: mean'
