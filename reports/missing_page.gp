# missing_page.gp - the PDF page of a listed page that could not be drawn (its data file is
# missing, or gnuplot failed on its figure): says which and why, so that every later page keeps
# the number the contents gives it. Parameters: name, why (make_report.sh).
reset
unset border; unset tics; unset key; unset grid
set lmargin at screen 0; set rmargin at screen 1; set tmargin at screen 1; set bmargin at screen 0
set xrange [0:1]; set yrange [0:1]
set label 1 name.': not drawn' at screen 0.03, 0.955 left font "DejaVu Sans,22"
set label 2 why at screen 0.03, 0.90 left font "DejaVu Sans,15"
plot -1 notitle
