// Benchmark scene (tools/bench --scenes): glass.ray written by hand for POV-Ray 3.7, with the
// same camera, objects, light and surfaces. Where POV-Ray needs other words for what RayStorm
// computes, a comment says why; docs/performance.md shows both pictures side by side.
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
}

light_source { <-30,50,30> color rgb 1 }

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

// glass: DIFFUSE [0,0,0], TRANSPAR [230,240,230], REFRINDEX 1.5, SPECULAR [255,255,255],
// REFEXP 60. RayStorm keeps (1 - TRANSPAR) of the surface's own colour and adds TRANSPAR times
// the refracted ray. In POV-Ray the refracted ray is multiplied by filter × pigment, which is
// TRANSPAR here, and the surface's own colour by 1 - filter: the ambient quotient makes up each
// channel's 1 - TRANSPAR. POV-Ray's phong ignores the filter and takes one amount for all
// channels: the mean of 1 - TRANSPAR (RayStorm's highlight is 0.098, 0.059, 0.098).
#declare GlassTranspar = <230,240,230>/255;
#declare GlassFilter = 240/255;
#declare GlassPigment = GlassTranspar / GlassFilter;
sphere {
  <-2.2,0.7,0.4>, 0.7
  material {
    texture {
      pigment { rgbf <GlassPigment.x, GlassPigment.y, GlassPigment.z, GlassFilter> }
      finish {
        ambient (<1,1,1> - GlassTranspar) / ((1 - GlassFilter) * GlassPigment)
        diffuse 0
        phong (3 - GlassTranspar.x - GlassTranspar.y - GlassTranspar.z) / 3
        phong_size 60
      }
    }
    // No fade: RayStorm's FOGLEN is 0, so only the two surfaces filter the light.
    interior { ior 1.5 }
  }
}
