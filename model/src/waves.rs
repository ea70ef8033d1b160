//! Waves: regular and irregular, long- and short-crested seas with seeded random phases; elevation and orbital kinematics in the ship frame.
