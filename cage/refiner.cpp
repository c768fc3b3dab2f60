// placeholder until the refiner lands
