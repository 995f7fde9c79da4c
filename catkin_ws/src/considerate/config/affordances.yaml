# Affordance table of the activity heuristic (thesis Section 3.2.4, Algorithms 3-2 and 3-3).
# Activities: eat, drink, watch_tv, chat, call, read, work, store, sleep, go_out, wash, others.
# Each object row lists P(a|o) for an object near the hands (hand) and in the eyesight (eye);
# a row is normalised to sum to 1 when loaded, so "1" everywhere means "equally likely".
# Object names are the detector's COCO class names (COCO or Darknet spelling).
alpha_hand: 1.0          # near the hands: within alpha_hand x the longer forearm (Alg. 3-2)
delta_eye_deg: 25        # in the eyesight: ear->nose vs ear->object angle below this (Alg. 3-2)
p_threshold: 0.40        # below this, the posture (sitting / standing / lying) is the answer
weights: {hand: 1.0, eye: 1.0, looking_at_hands: 1.0}   # w_h, w_e, w_E of Eq. (3-11)
# P_E(a | the person looks at their own hands)
looking_at_hands: {eat: 1, read: 1, work: 1, wash: 1, store: 1, call: 1}
objects:
  mouse: {hand: {work: 1}}                                   # Eq. (3-14)
  keyboard: {hand: {work: 1}, eye: {work: 1}}
  laptop: {hand: {work: 1}, eye: {work: 2, watch_tv: 1}}
  tvmonitor: {eye: {work: 1, watch_tv: 1}}                   # Eq. (3-14)
  remote: {hand: {watch_tv: 1}, eye: {watch_tv: 1}}          # Table 5-3
  sofa: {hand: {watch_tv: 1, chat: 1, call: 1, read: 1, work: 1, sleep: 1}}   # Table 5-3
  chair: {}                                                  # Table 5-3: says nothing alone
  bed: {hand: {sleep: 1}, eye: {sleep: 1}}
  book: {hand: {read: 1}, eye: {read: 1}}
  cell phone: {hand: {call: 1}, eye: {call: 1, read: 1}}
  person: {eye: {chat: 1}}                                   # Table 5-4: looking at someone
  cup: {hand: {drink: 1}, eye: {drink: 1}}
  bottle: {hand: {drink: 1}, eye: {drink: 1}}
  wine glass: {hand: {drink: 1}, eye: {drink: 1}}
  bowl: {hand: {eat: 1}, eye: {eat: 1}}
  fork: {hand: {eat: 1}, eye: {eat: 1}}
  knife: {hand: {eat: 1}, eye: {eat: 1}}
  spoon: {hand: {eat: 1}, eye: {eat: 1}}
  sandwich: {hand: {eat: 1}, eye: {eat: 1}}
  pizza: {hand: {eat: 1}, eye: {eat: 1}}
  banana: {hand: {eat: 1}, eye: {eat: 1}}
  apple: {hand: {eat: 1}, eye: {eat: 1}}
  orange: {hand: {eat: 1}, eye: {eat: 1}}
  donut: {hand: {eat: 1}, eye: {eat: 1}}
  cake: {hand: {eat: 1}, eye: {eat: 1}}
  dining table: {hand: {eat: 2, work: 1}}
  refrigerator: {hand: {store: 2, eat: 1}, eye: {store: 1}}
  microwave: {hand: {store: 1, eat: 1}}
  oven: {hand: {store: 1, eat: 1}}
  backpack: {hand: {go_out: 1, store: 1}, eye: {store: 1}}
  handbag: {hand: {go_out: 1, store: 1}, eye: {store: 1}}
  suitcase: {hand: {go_out: 1, store: 1}, eye: {store: 1}}
  umbrella: {hand: {go_out: 1}}
  sink: {hand: {wash: 1}, eye: {wash: 1}}
  toothbrush: {hand: {wash: 1}, eye: {wash: 1}}
  hair drier: {hand: {wash: 1}}
  toilet: {hand: {wash: 1}}
