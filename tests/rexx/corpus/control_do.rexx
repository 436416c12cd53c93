/* DO loops of every kind, LEAVE, ITERATE, END names */
do i = 1 to 3; say 'to' i; end
do i = 10 to 1 by -3; say 'by' i; end
do i = 1 by 2 for 3; say 'for' i; end
do i = 1.0 to 2 by 0.5; say 'decimal' i; end
say 'after' i
do 3; say 'three times'; end
do n = 0 to -1; say 'never'; end
do j = 1 while j < 4; say 'while' j; end
do j = 1 until j >= 3; say 'until' j; end
k = 0
do forever; k = k + 1; if k > 2 then leave; say 'forever' k; end
do i = 1 to 5; if i // 2 = 0 then iterate; say 'odd' i; end i
do outer = 1 to 3
  do inner = 1 to 3
    if inner = 2 then iterate outer
    if outer = 3 then leave outer
    say outer inner
  end inner
end outer
do
  say 'simple group'
end
count = 2; do count; say 'count' count; count = 5; end
do i = 1 to 3; i = i + 1; say 'changed' i; end
x = 0; do while x < 3; x = x + 1; end; say 'x' x
do i = 1 to 2 by 1 for 5 while i < 10; say 'all' i; end
do i = 5 for 0; say 'zero for'; end
do i=1 to 3
  'CMD' i
end
