/* VALUE, SYMBOL, SOURCELINE, TRACE, NOP, labels in odd places */
x = 'abc'
say value('x') value('X', 'new') x
say symbol('x') symbol('y') symbol('.5') symbol('+')
y.1 = 'one'; k = 1
say value('y.k') value('y.1')
say sourceline() sourceline(1)
trace o
say trace()
trace n
nop
say 'labels'
signal over
say 'skipped'
over: ; say 'over'
do i = 1 to 2
  if i = 1 then iterate
  say 'i' i
end
