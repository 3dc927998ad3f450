# Simulated object detector (src/ssr/sim/detector.hpp). Every key is optional; defaults are in
# DetectorOptions. Override from the command line with --set detector.<key>=<value>.
#
# recall = max_recall * sigmoid((far_distance - d) / distance_width)
#                     * sigmoid((pixels - half_pixels) / pixel_width)
perfect: false            # true: every visible instance, true label, confidence 1, no false positives
min_pixels: 20            # instances with fewer visible depth pixels are never detected
max_recall: 0.95
far_distance: 5.0         # m: recall halves here (D435i-class depth, a COCO-class detector)
distance_width: 0.8       # m
half_pixels: 80           # visible pixels (of 160 x 120) where recall halves
pixel_width: 30
confidence_mean: 0.85
confidence_per_metre: 0.04
confidence_stddev: 0.08
min_confidence: 0.05
confused_confidence_scale: 0.8   # a wrong label comes with a lower confidence
confusions:               # per detection of `from`, the chance it is reported as `to`
  - {from: chair, to: stool, probability: 0.06}
  - {from: chair, to: office_chair, probability: 0.04}
  - {from: stool, to: chair, probability: 0.10}
  - {from: sofa, to: armchair, probability: 0.06}
  - {from: armchair, to: sofa, probability: 0.10}
  - {from: armchair, to: chair, probability: 0.06}
  - {from: bed, to: sofa, probability: 0.03}
  - {from: tv_monitor, to: laptop, probability: 0.04}
  - {from: laptop, to: tv_monitor, probability: 0.08}
  - {from: table, to: desk, probability: 0.08}
  - {from: desk, to: table, probability: 0.10}
  - {from: cabinet, to: chest_of_drawers, probability: 0.08}
  - {from: chest_of_drawers, to: cabinet, probability: 0.10}
  - {from: plant, to: vase, probability: 0.03}
  - {from: toilet, to: sink, probability: 0.02}
false_positives_per_frame: 0.02   # Poisson mean: about one phantom detection per 50 frames
false_positive_categories: [chair, plant, tv_monitor, sofa, bed, toilet, bottle, cup, book, vase]
false_positive_confidence_min: 0.2
false_positive_confidence_max: 0.6
false_positive_pixels: 40
