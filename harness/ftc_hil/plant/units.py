"""JSBSim's slug-ft-s units in SI: each is the SI value of one JSBSim unit (multiply to get SI)."""

FT_M = 0.3048
SLUGFT3_KGPM3 = 515.378818
PSF_PA = 47.88025898
LBS_N = 4.4482216152605
SLUG_KG = 14.59390294
RANKINE_K = 5.0 / 9.0
KNOT_MPS = 0.514444
