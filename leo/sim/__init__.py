"""The simulated world: the scene in physics, Leo's body in it, perception, rendering, video."""
