// Included: its commands come in its place.
SPHERE "two words" <0,0,0> 1
