// Benchmark scene (tools/bench --scenes): soft.ray written by hand for POV-Ray 3.7, with the
// same camera, objects, light, surfaces and samples: an 8x8 jittered area light and 16 lens
// samples in every pixel. Where POV-Ray needs other words for what RayStorm computes, a comment
// says why; docs/performance.md shows both pictures side by side.
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 6       // RayStorm's depth: the primary ray and five more levels
  adc_bailout 0.002       // RayStorm stops rays that would add less than this
  ambient_light rgb 20/255 // SETWORLD's ambient
}

background { rgb <30,30,255>/255 }

// SETCAMERA <-6,1.5,-1.5> <0,0.6,0> <0,1,0> 50 40: left-handed like POV-Ray, FOVX and FOVY are
// the full angles, so the right and up vectors over a unit direction are 2·tan(FOV/2) long.
#declare Eye = <-6,1.5,-1.5>;
#declare Forward = vnormalize(<0,0.6,0> - Eye);
#declare Right = vnormalize(vcross(y, Forward)) * 2 * tan(radians(50/2));
#declare Up = vnormalize(vcross(Forward, Right)) * 2 * tan(radians(40/2));
camera {
  perspective
  location Eye
  // RayStorm samples a pixel at its integer position, POV-Ray at its centre: the direction
  // moves half a pixel left and down so that both trace the same rays.
  direction Forward - Right * 0.5 / 640 - Up * 0.5 / 512
  right Right
  up Up
  // FOCALDIST 6.2, APERTURE 0.15 with ANTIALIAS 4: 16 lens samples in every pixel, all of them
  // (a minimum of 16 keeps POV-Ray from stopping early where they agree). RayStorm's lens is a
  // square of half-side APERTURE, POV-Ray's a disk of radius aperture/4; the disk that spreads
  // its points as far (the same mean square radius) has radius sqrt(4/3)·APERTURE. Against a
  // converged rsrun picture it came closer than bench/accuracy's 4·APERTURE (docs/performance.md).
  // RayStorm keeps a sphere of radius FOCALDIST sharp, POV-Ray the plane through the point at
  // that distance straight ahead.
  aperture 4 * sqrt(4/3) * 0.15
  blur_samples 16, 16
  focal_point Eye + 6.2 * Forward
}

// SIZE 4 with DISTRIB SOFTSHADOW 8 and RANDJIT: 8x8 shadow rays, each at a random point of its
// cell of a disk of radius 4 that faces the shaded point. POV-Ray's circular, oriented light is
// that disk; it puts its 8 grid points from one end of an axis to the other and jitters each by
// half a cell, so its samples reach 8/7 of half the axis: axes of 2·4·7/8 = 7 cover radius 4.
// No adaptive: every one of the 64 rays is traced, as in RayStorm.
light_source {
  <-30,50,30> color rgb 1
  area_light <7,0,0>, <0,0,7>, 8, 8
  jitter circular orient
}

// planesurf: DIFFUSE [155,0,0], the checker's odd cells [50,0,0]. RayStorm adds AMBIENT (white)
// times the world's ambient whatever the diffuse colour; POV-Ray multiplies ambient by the
// pigment, so green and blue are 1e-4 instead of 0 (a diffuse error below 0.03 of a level) and
// the finish's ambient is the quotient.
#declare PlaneCell = texture {
  pigment { rgb <155/255, 1e-4, 1e-4> }
  finish { ambient <255/155, 1e4, 1e4> diffuse 1 }
}
#declare PlaneOddCell = texture {
  pigment { rgb <50/255, 1e-4, 1e-4> }
  finish { ambient <255/50, 1e4, 1e4> diffuse 1 }
}
// IMTEXTURE checker.itx POS <.1,.1,.1> SIZE <2,2,2>: p = (hit - POS) / SIZE, and cells where
// floor(p.x) + floor(p.y) + floor(p.z) is odd take the parameter colour, as in POV-Ray's
// checker, whose second texture takes the odd cells.
plane {
  y, 0
  texture { checker texture { PlaneCell } texture { PlaneOddCell } scale 2 translate <.1,.1,.1> }
}

// spheresurf: DIFFUSE [20,20,20], REFLECT [230,230,230], SPECULAR [255,255,255], REFEXP 40.
// RayStorm's highlight is POV-Ray's phong: specular × cos^REFEXP of the mirrored ray and the
// light, neither scaled by the pigment.
sphere {
  <0,1,0>, 1
  texture {
    pigment { rgb 20/255 }
    finish { ambient 255/20 diffuse 1 phong 1 phong_size 40 reflection { rgb 230/255 } }
  }
}
