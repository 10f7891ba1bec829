# abi_c_consumer with the pyramid inscribed in the friction cone: every certified force then lies inside the true
# circular cone of the assumed mu.
controller:
  friction_pyramid: inscribed
