/* Commands, ADDRESS, RC and RESULT */
options results
'SETSCREEN 160 128'
frames = 17
'ALIGNMENT 0 ' frames+2 ' <0,0,360>'
CLEANUP
ANTIALIAS 1
g = .2
'POSITION' 1 2 '<0,'10 - g',0>'
say 'rc' rc
address RAYSTORM.1
'SPHERE s <0,0,0> 1'
address WORKBENCH 'RayStorm_Start'
address WORKBENCH WaitForPort RAYSTORM.1
'STILL RAYSTORM'
address workbench
'NOW COMMAND ENV'
address
'BACK TO RAYSTORM'
address value 'RAYSTORM'
'VALUE ADDRESS'
say address()
GETERRORSTR 24
say result
GETERRORSTR 999
say result
'NEWSURFACE x'
say result
x = 'SAVEPIC bounce' || RIGHT(7,4,0) || '.iff'
x
i = 3; 'STARTRENDER QUICK FROM 'i' TO 'i+1
do i=0 to 2
  'SAVEPIC frame' || right(i+1,4,0) || '.iff'
end
