# Activity checks on the real-photo evaluation set (images and labels: ground_truth.yaml next to
# this file; images fetched by scripts/fetch_test_images.sh).
#
# Rule for every person in ground_truth.yaml that has an `activity`: the heuristic's answer for
# that person (matched by IoU >= 0.5 to the labelled box) should equal it; for the pose
# fall-backs (standing / sitting / lying) an answer of the same pose counts, and so does
# "others" with that pose.
#
# The cases below add what the labels alone do not say: `expect_not` lists activities the
# heuristic must NOT report for that person even though an object that suggests them is near
# (a phone held at the hip is not a call, a clock held to the face is nothing on the list).
# `person` is the index into that image's `people` list; `object` the index into its `objects`.
#
# Coverage is thin: of the activities only `drink` is shown in these package-shipped photos;
# call, read, work, watch_tv, eat, store, sleep, wash, go_out and chat have no real-photo case
# here.
cases:
  - image: faceapi_sample3.jpg
    person: 0
    expect: drink
    object: 0          # cup (a glass with a straw) held in her left hand at chest height
    why: "glass held in the hand in front of the chest, seated on a couch"
  - image: faceapi_sample3.jpg
    person: 2
    expect: sitting
    expect_not: [call]
    object: 1          # cell phone held at the hip
    why: "phone in the hand at hip height, not at the ear"
  - image: faceapi_sample4.jpg
    person: 2
    expect: standing
    expect_not: [call]
    object: 0          # cell phone held at waist height behind another person
    why: "phone in the hand at waist height, not at the ear"
  - image: ultralytics_bus.jpg
    person: 1
    expect: standing
    expect_not: [call]
    object: 1          # cell phone (small, difficult) in his left hand at the hip
    why: "phone at the hip while walking"
  - image: faceapi_sample2.jpg
    person: 0
    expect: sitting
    expect_not: [call]
    object: 0          # cell phone lying on the couch, not held
    why: "the phone lies on the seat; her hand is at her mouth"
  - image: opencv_clock_webcam.jpeg
    person: 0
    expect_not: [call, drink, eat, read]
    object: 0          # clock held in front of the face
    why: "an object held to the face that is none of cup, phone, book, food"
  - image: faceapi_sample1.jpg
    person: 0
    expect: sitting
    why: "a wine glass stands in front of her but she does not hold it; the label stays the pose"
  - image: skimage_coffee.png
    expect_people: 0
    why: "a cup and a spoon but no person: no activity may be reported"
  - image: darknet_dog.jpg
    expect_people: 0
    why: "dog, bicycle and truck but no person"
