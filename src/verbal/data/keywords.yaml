# Keyword dictionary for verbal perception (Section 3.3 of the thesis).
#
# Matching: words are lower-cased and stemmed ("headaches" = "headache",
# "coughing" = "cough"), known people's names are taken out first (they
# become whom the request is about), `ignore_words` are dropped, and the
# longest phrase wins where phrases overlap. A phrase is negated ("I don't
# need medicine") by a negation at most `negation_window` words before it in
# the same clause; commas and `clause_words` end a clause.
#
# Functions: `priority` fixes a class of Table 5-5; left out, a physical
# condition of the target makes the request physical, else the sentence's
# VADER mood ranks it. A condition belongs to the person nearest to it in its
# clause, else the speaker. `target`: speaker, or mentioned (the person
# nearest in the phrase's clause, a speaker word meaning the speaker; else
# the first other person named; else the speaker). `steps` become chained
# instructions, each waiting for the one before; `duration` is the shorthand
# for one step at the target. A person with a condition that no requested
# function serves gets the condition's `function`.
# Step functions and names follow scenarios/household_day.yaml.
# Replies: {source} speaker, {target} person it is about, {target_state}
# "Alex feels bad and" / "Alex has a headache and" / "Alex".

ignore_words: [a, an, the, please, some, just, really, kindly, now, quickly]
negations: [not, no, never, without, dont, doesnt, didnt, cant, wont, isnt, arent, havent, neither, nor]
negation_exceptions: [forget]
negation_window: 4
clause_words: [but, and, so, because, although, though, however, then]
# The speaker's own words: a phrase's target is the person nearest to it in
# its clause, and these stand for the speaker ("Dana has a fever, chat with me").
speaker_words: [i, me, my, myself, mine, "i'm", "i've", "i'll", "i'd"]
neutral_phrases:
  - fell asleep
  - fall asleep
  - falling asleep
  - fall in love
  - pain in the neck

moods:
  negative: feels bad
  neutral: ""
  positive: ""

fallback:
  negative: encourage

no_request_reply: "I am listening, {source}. Tell me if you need something."

conditions:
  - name: headache
    phrases: [headache, migraine, head hurts, head is hurting, head aches, my head is killing me]
    says: has a headache
    function: bring_medicine
  - name: fever
    phrases: [fever, feverish, have a temperature, high temperature, feel hot, burning up]
    says: has a fever
    function: bring_medicine
  - name: sore_throat
    phrases: [sore throat, throat hurts, throat is sore, scratchy throat]
    says: has a sore throat
    function: bring_water
  - name: cough
    phrases: [cough, coughing]
    says: has a cough
    function: bring_water
  - name: pain
    phrases: [pain, painful, hurt, hurts, ache, aching, sore, stomach ache, back pain, chest pain, toothache]
    says: is in pain
    function: call_caregiver
  - name: fall
    phrases: [fall, fell, fallen, fell down, slipped, tripped, can't get up, cannot get up, on the floor]
    says: may have fallen
    function: call_caregiver
  - name: dizzy
    phrases: [dizzy, faint, lightheaded, light headed, room is spinning]
    says: feels dizzy
    function: call_caregiver
  - name: sick
    phrases: [sick, unwell, ill, nauseous, nausea, throw up, vomit, vomiting]
    says: feels sick
    function: call_caregiver
  - name: breathing
    phrases: [can't breathe, cannot breathe, short of breath, hard to breathe]
    says: cannot breathe well
    function: call_caregiver
  - name: bleeding
    phrases: [bleeding, blood, cut myself]
    says: is bleeding
    function: call_caregiver

functions:
  - name: chat
    phrases: [chat, talk to me, talk with me, talk to, talk with, keep me company, lonely, have a conversation, someone to talk to]
    target: mentioned
    duration: 60
    reply: "{target_state} may need to chat."
  - name: encourage
    phrases: [cheer me up, cheer up, encourage, encouragement, motivate, motivation, say something nice]
    target: mentioned
    duration: 30
    reply: "{target_state} could use some encouragement."
  - name: check_status
    phrases: [check on, check up on, check in on, check status, look in on, look after, see how, how is doing, how's doing, how is feeling, how's feeling, is okay, is ok, is alright]
    target: mentioned
    steps:
      - {function: check_status, at: target, duration: 20}
      - {function: report, at: source, duration: 15}
    reply: "I will check on {target} and report back to {source}."
  - name: bring_medicine
    phrases: [medicine, medication, medications, meds, pill, pills, tablet, tablets, painkiller, aspirin, ibuprofen, paracetamol, cough syrup]
    priority: physical
    target: mentioned
    duration: 30
    reply: "{target_state} needs medicine."
  - name: bring_water
    phrases: [water, something to drink, a drink, thirsty, cup of tea, glass of juice]
    target: mentioned
    duration: 20
    reply: "{target_state} would like something to drink."
  - name: bring_item
    phrases: [bring, fetch, get me, hand me, pass me, grab me]
    general: true
    target: mentioned
    duration: 30
    reply: "{target_state} would like me to bring something."
  - name: call_caregiver
    phrases: [call the caregiver, call caregiver, get the caregiver, call the nurse, call a doctor, call an ambulance, ambulance, emergency, call for help, get help, i need help, help help]
    priority: physical
    target: mentioned
    duration: 40
    reply: "{target_state} needs the caregiver; I will call them."
  - name: remind
    phrases: [remind, reminder, don't let me forget, set an alarm, alarm]
    exclusive: true
    target: mentioned
    duration: 10
    reply: "I will remind {target}."
  - name: play_music
    phrases: [play music, play some music, play a song, play songs, music, song, put on music, play piano, piano, sing, can't sleep, cannot sleep, can't fall asleep, cannot fall asleep]
    target: mentioned
    duration: 20
    reply: "{target_state} would like some music."
