/* Recursive procedure in the shape of fractal.sce, addressed to RAYSTORM */
signal on error
options results
address RAYSTORM.1
maxiterations = 3
iter = 0
call create 0,0,0,1,0,iter
exit 0
create: procedure expose maxiterations
parse arg x,y,z,size,from,iter
iter=iter+1
if iter > maxiterations then
	return
'SPHERE s <' || x || ',' || y || ',' || z || '>' size
if from ~= 2 then
	call create x+size*1.5,y,z,size*0.5,1,iter
if from ~= 1 then
	call create x-size*1.5,y,z,size*0.5,2,iter
if from ~= 4 then
	call create x,y+size*1.5,z,size*0.5,3,iter
return
error: say 'error' rc sigl; exit 1
