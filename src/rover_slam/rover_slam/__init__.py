"""EKF-SLAM (eqs. 37-43) with unknown data association: a sparse EKF in numpy."""
