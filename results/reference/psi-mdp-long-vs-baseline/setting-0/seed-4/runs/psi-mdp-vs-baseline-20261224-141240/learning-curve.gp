set terminal svg size 800,700 noenhanced
set output 'learning-curve.svg'
set datafile separator ','
set multiplot layout 2,1; set xlabel 'update'; set ylabel 'mean_reward'; plot 'metrics.csv' using 1:5 with points pt 7 ps 0.3 title 'mean_reward', '' using 1:5 smooth bezier lw 2 title 'trend'; set xlabel 'training match'; set ylabel 'goals for - against'; plot 'matches.csv' using 1:(column(5)-column(6)) with impulses title 'goal difference', '' using 1:(column(5)-column(6)) smooth bezier lw 2 title 'trend'; unset multiplot
