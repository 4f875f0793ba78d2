# text_page.gp - one text page of validation.pdf (page 1, the contents, the appendix tables):
# datadir/<name>.dat, tab separated, one label a row: x, y (screen fractions), font (heading |
# text | small), colour (black | fail | grey), text. validation/report_pages.cpp has already
# wrapped, paginated and placed every line; this only draws them. The sizes are the ones the
# C++ measured its line widths with (validation/figures/text_layout.cpp), for the PDF page.
#   gnuplot -e "datadir='D'; outdir='O'; rep='reports'; name='page_verdicts_01'" text_page.gp     -> page_verdicts_01.pdf
reset
load rep.'/common.gp'
if (!embedded) { eval pdfterm; set output outdir.'/'.name.'.pdf' }
set datafile separator "\t"
set datafile commentschars ""     # a '#' in the text is text
unset border; unset tics; unset key; unset grid
set lmargin at screen 0; set rmargin at screen 1; set tmargin at screen 1; set bmargin at screen 0
set xrange [0:1]; set yrange [0:1]
f = datadir.'/'.name.'.dat'
tcol(s) = s eq 'fail' ? 0xc0392b : (s eq 'grey' ? 0x777777 : 0x000000)
at(font) = strcol("font") eq font ? column("y") : NaN
plot f using "x":(at('heading')):(strcol("text")):(tcol(strcol("colour"))) with labels left font "DejaVu Sans,22" tc rgb variable notitle, \
     f using "x":(at('text')):(strcol("text")):(tcol(strcol("colour"))) with labels left font "DejaVu Sans Mono,13" tc rgb variable notitle, \
     f using "x":(at('small')):(strcol("text")):(tcol(strcol("colour"))) with labels left font "DejaVu Sans Mono,10" tc rgb variable notitle
if (!embedded) { unset output }
