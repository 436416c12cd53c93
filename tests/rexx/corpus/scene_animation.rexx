/* A scene in the style of the original scripts: keyframes computed in loops */
signal on error
options results
address RAYSTORM
frames = 24
'SETSCREEN 160 128'
'NEWACTOR ball <0,10,0>'
pos = 10; speed = 0; g = 0.35
do i = 0 to frames - 1
  'POSITION' i i+1 '<0,'pos',0>'
  pos = pos + speed
  if pos <= 1 & speed < 0 then speed = -speed * 0.8
  else speed = speed - g
end
angle = 0
do i = 0 to frames - 1 by 4
  angle = angle + 360 / frames * 4
  'ALIGNMENT' i i+4 '<0,'angle',0>'
end
do i = 1 to 5
  px = (i - 3) * 2.5; z = i * i / 3
  'SPHERE s'i '<'px',1,'z'>' 0.5 + i / 10
end
do i = 0 to frames - 1
  'STARTRENDER QUICK FROM 'i' TO 'i+1
  'SAVEPIC ball' || right(i, 4, 0) || '.png PNG'
end
'CLEANUP'
exit 0
error:
say 'Error' rc 'in line' sigl ':'
GETERRORSTR rc
say result
exit 0
