# Keyword dictionary for verbal perception (Section 3.3 of the thesis).
#
# Matching: words are lower-cased and stemmed ("headaches" = "headache",
# "coughing" = "cough"); the home's places (graph node names, the room names
# of `place_aliases`, the home's own places file) and known people's names are
# taken out first (they become where and whom the request is about), pronouns
# stand for the last person named, `ignore_words` are dropped, and the longest
# phrase wins where phrases overlap. A phrase is negated ("I don't need
# medicine") by a negation at most `negation_window` words before it in the
# same clause; commas and `clause_words` end a clause.
#
# Functions: `priority` is the class of Table 5-5 by what the function is
# (left out: neutral). A physical condition of the target makes any request
# physical; a negative state of the target (a `class: negative` condition, or a
# negative VADER score on a sentence with a `state_words` word) raises it to
# negative. Cheerful or polite words never change it. A condition belongs to
# the person nearest to it in its clause, else the speaker. `target`: speaker,
# or mentioned (the person nearest in the phrase's clause, a speaker word
# meaning the speaker; else the first other person named; else the speaker).
# `steps` become chained instructions, each waiting for the one before;
# `duration` is the shorthand for one step at the target. A person with a
# condition that no requested function serves gets the condition's `function`
# (of several emotions, the first one's). `answer` functions are questions the
# robot answers at once. `needs_place`: without a place or person, the robot
# asks where; `movement`: a request to go somewhere (a place anywhere in the sentence is its
# destination). `timed`: a time in the sentence delays the instruction.
# `general` functions give way to a specific one in the sentence (or, with
# `general_scope: clause`, in their clause).
# Step functions and names follow scenarios/household_day.yaml.
# Replies: {source} speaker, {target} person it is about, {target_state}
# "Alex feels bad and" / "Alex has a headache and" / "Alex", {place} where it
# is done ("the kitchen"), {when} "at 20:00" / "in 20 minutes" / nothing.

ignore_words: [a, an, the, please, some, just, really, kindly, quickly, robot, pepper, hey, oh, so, very, little, bit, quick]
negations: [not, no, never, without, dont, doesnt, didnt, cant, wont, isnt, arent, havent, neither, nor, used]
negation_exceptions: [forget, stop]
negation_window: 4
clause_words: [but, and, so, because, although, though, however, then, while]
# The speaker's own words: a phrase's target is the person nearest to it in
# its clause, and these stand for the speaker ("Dana has a fever, chat with me").
speaker_words: [i, me, my, myself, mine, "i'm", "i've", "i'll", "i'd", im, ive, here]
pronouns: [he, him, his, himself, she, her, hers, herself, "he's", "she's", "he'd", "she'd"]
state_words: [feel, feeling, felt, seem, seems, seemed, look, looks, sound, sounds]
room_words: [room, bedroom]
not_destination_words: [from, of]
location_words: [in, at, by, near, inside]
object_words: [phone, laptop, tablet, kitchen, bedroom, bathroom, front, back, cupboard, car]
filler_words: [set, for, to, about, now, you, can, could, would, will, up, reminder, remind]
request_phrases: [can you, could you, would you, will you, would you mind, you can, you might, might you, i wonder if you, i wonder whether you, i need you to, i want you to, "let's", can we, could we, could i, can i, may i, "i'd like", i would like, would like, "i'd love", would love, love to hear, i want, wants to, want to hear, do you know any, turn on, switch on, do something, do that, do it, do this]
recovered_phrases: [fine now, better now, gone now, ok now, okay now, all better, settled down, passed now, gone away, went away, feeling better, feel better]
vague_times: [later, sometime, some time, soon, another time, not now]
cancel_phrases: [never mind, nevermind, forget it, forget about it, no thanks, nothing, cancel that, "it's fine", doesn't matter]
unknown_places: [there, over there, in there, other room, next room, that room, this room, garage, garden, attic, basement, cellar, yard, balcony, terrace, shed, loft, porch, pantry, laundry room, utility room, upstairs, downstairs, outside, bathroom, toilet, restroom, washroom, basement]
neutral_phrases:
  - fell asleep
  - fall asleep
  - falling asleep
  - fall in love
  - pain in the neck
  - sit down
  - lie down
  - calm down
  - slow down
  - down the hall
  - look forward
  - feel free
  - good time
  - on time

# Room names that mean the same kind of place: a graph node named like one
# entry answers to all of them. The home's own names are in its places file.
place_aliases:
  - [living room, lounge, sitting room, family room, front room, sofa, couch, tv, television]
  - [kitchen, stove, cooker, fridge]
  - [dining room, dining table, dining area]
  - [bedroom, bed]
  - [office, study, desk, home office, work room]
  - [bathroom, toilet, restroom, washroom, loo, shower]
  - [alley, hallway, corridor, landing, passage]
  - [welcome place, entrance, front door, hall, entry, doorway, door]
  - [charging place, charger, charging station, dock, your dock, your base, where you charge, charge]
  - [caregiver place, nurse station, caregiver desk, caregiver corner]

moods:
  negative: feels bad
  neutral: ""
  positive: ""

fallback:
  negative: encourage

no_request_reply: "I am listening, {source}. Tell me if you need something."

questions:
  where_to: "Where should I go, {source}? I know {places}."
  whom: "Whom do you mean, {source}?"
  when: "When should I remind you, {source}?"
  what: "What would you like me to do, {source}?"
  dropped: "All right, {source}."

conditions:
  - name: headache
    phrases: [headache, migraine, head hurts, head is hurting, head aches, my head is killing me, splitting head, head is pounding, head is throbbing]
    says: has a headache
    function: bring_medicine
  - name: fever
    phrases: [fever, feverish, have a temperature, high temperature, feel hot, burning up, chills, shivering]
    says: has a fever
    function: bring_medicine
  - name: sore_throat
    phrases: [sore throat, throat hurts, throat is sore, scratchy throat, scratchy, hurts to swallow, throat is killing me]
    says: has a sore throat
    function: bring_water
  - name: cough
    phrases: [cough, coughing, coughs]
    says: has a cough
    function: bring_water
  - name: cold
    phrases: [have a cold, caught a cold, got a cold, getting a cold, coming down with, flu, runny nose, nose is running, stuffy, blocked nose, sneezing, congested]
    says: has a cold
    function: bring_medicine
  - name: pain
    phrases: [pain, painful, hurt, hurts, ache, aches, aching, sore, stomach ache, back pain, chest pain, toothache, killing me, cramp, cramps, stiff]
    says: is in pain
    function: bring_medicine
  - name: injury
    phrases: [cut, burn, burned, burnt, scald, scalded, bruise, bruised, sprain, sprained, twisted, broke my, injured, hurt myself, hurt my, bumped my head, banged my head, hit my head, bumped head, banged head, hit head, swollen, bitten, stung]
    says: is hurt
    function: call_caregiver
  - name: fall
    phrases: [fall, fell, fallen, fell down, fell over, slipped, tripped, tumble, tumbled, can't get up, cannot get up, get myself up, on the floor]
    says: may have fallen
    function: call_caregiver
  - name: dizzy
    phrases: [dizzy, faint, lightheaded, light headed, room is spinning, spinning, pass out, passing out, blacked out]
    says: feels dizzy
    function: call_caregiver
  - name: sick
    phrases: [sick, unwell, ill, nauseous, nausea, throw up, vomit, vomiting, queasy]
    says: feels sick
    function: call_caregiver
  - name: breathing
    phrases: [can't breathe, cannot breathe, short of breath, hard to breathe, trouble breathing, catch my breath, catching my breath, out of breath, breathless, wheezing]
    says: cannot breathe well
    function: call_caregiver
  - name: bleeding
    phrases: [bleeding, blood, bleed]
    says: is bleeding
    function: call_caregiver
  # Negative emotional states: no physical need, but the person's requests are
  # raised to the negative class.
  - name: lonely
    class: negative
    phrases: [lonely, alone, on my own, isolated, no one to talk to, nobody to talk to, nobody has talk to me, no one has talk to me, nobody talk to me, miss, missing, bored, boring, nothing to do]
    says: feels lonely
    function: chat
  - name: sad
    class: negative
    phrases: [sad, down, depressed, unhappy, miserable, crying, cry, cried, upset, heartbroken, feeling low, feel low, low today, grief, grieving, can't cope, cannot cope, too much for me, is too much]
    says: feels sad
    function: encourage
  - name: scared
    class: negative
    phrases: [scared, afraid, frightened, terrified, fear, spooked, stay with me]
    says: is frightened
    function: chat
  - name: worried
    class: negative
    phrases: [nervous, anxious, anxiety, panic, panicking, worried, worry, worrying, nightmare, bad dream, dreadful dream, horrible dream, terrible dream, awful dream, stressed, stress, overwhelmed, frustrated, angry, fed up]
    says: is worried
    function: encourage
  - name: sleepless
    class: negative
    phrases: [can't sleep, cannot sleep, can't fall asleep, cannot fall asleep, can't get back to sleep, insomnia, awake all night, trouble sleeping]
    says: cannot sleep
    function: play_music

functions:
  - name: chat
    phrases: [chat, talk to me, talk with me, talk to, talk with, keep me company, keep company, have a conversation, someone to talk to, conversation, company]
    target: mentioned
    duration: 60
    reply: "{target_state} may need to chat."
  - name: encourage
    phrases: [cheer me up, cheer up, encourage, encouragement, motivate, motivation, say something nice, something kind, kind words, comfort]
    general: true
    target: mentioned
    duration: 30
    reply: "{target_state} could use some encouragement."
  - name: check_status
    phrases: [check, check on, check up on, check in on, check status, check if, check whether, go check, look in on, look after, see how, see if, see whether, how is doing, how's doing, how is feeling, how's feeling, is okay, is ok, is alright, is all right, is fine, make sure, pop in on, peek in on, find out how, getting on, is awake]
    target: mentioned
    steps:
      - {function: check_status, at: target, duration: 20}
      - {function: report, at: source, duration: 15}
    reply: "I will check on {target} and report back to {source}."
  - name: bring_medicine
    phrases: [medicine, medication, medications, meds, pill, pills, tablet, tablets, painkiller, aspirin, ibuprofen, paracetamol, cough syrup, inhaler, vitamin, vitamins, insulin, prescription, eye drops, ointment, plaster, bandage]
    priority: physical
    target: mentioned
    duration: 30
    reply: "{target_state} needs medicine."
  - name: bring_water
    phrases: [water, something to drink, a drink, drink, thirsty, cup of tea, tea, coffee, juice, glass of juice, glass of water, glass of milk, milk, lemonade, hot chocolate, cocoa, soda, cola, cuppa, squash]
    target: mentioned
    duration: 20
    reply: "{target_state} would like something to drink."
  - name: bring_item
    phrases: [bring, fetch, get me, hand me, pass me, grab me, grab, take, i need my, carry]
    general: true
    general_scope: clause
    target: mentioned
    duration: 30
    reply: "{target_state} would like me to bring something."
  - name: call_caregiver
    serves_all: true
    phrases: [call the caregiver, call caregiver, get the caregiver, call the nurse, call a doctor, call an ambulance, ambulance, emergency, call for help, get help, i need help, help help]
    priority: physical
    target: mentioned
    duration: 40
    reply: "{target_state} needs the caregiver; I will call them."
  - name: remind
    phrases: [remind, reminder, don't let me forget, set an alarm, alarm, wake me up]
    exclusive: true
    timed: true
    target: mentioned
    duration: 10
    reply: "I will remind {target} {when}."
  - name: play_music
    phrases: [play music, play some music, play a song, play songs, music, song, songs, put on music, play piano, piano, sing, singing, jazz, classical, tune, tunes, playlist, album]
    priority: positive
    target: mentioned
    duration: 20
    reply: "{target_state} would like some music."
  - name: play
    phrases: [play, put on]
    general: true
    general_scope: clause
    priority: positive
    target: mentioned
    steps:
      - {function: play_music, at: target, duration: 20}
    reply: "{target_state} would like some music."
  - name: play_audio
    phrases: [radio, podcast, podcasts, audiobook, audio book, read news, read me news, read out news, news on, hear news, listen to, episode, chapter]
    priority: positive
    target: mentioned
    duration: 30
    reply: "{target_state} would like to listen to something."
  - name: tell_story
    phrases: [story, stories, joke, jokes, something funny, make me laugh, fairy tale, poem, funny]
    priority: positive
    target: mentioned
    duration: 30
    reply: "I will tell {target} a story."
  - name: play_game
    phrases: [game, games, play a game, quiz, riddle, riddles, cards, card game, chess, checkers, bingo, trivia, i spy, puzzle, crossword, twenty questions, seek, rock paper scissors, play with me, play with, sudoku, scrabble, dominoes]
    priority: positive
    target: mentioned
    duration: 60
    reply: "{target_state} would like to play a game."
  - name: dance
    phrases: [dance, dancing, dance moves, boogie, your moves]
    priority: positive
    target: mentioned
    duration: 30
    reply: "I will dance for {target}."
  - name: assist
    phrases: [help me, help, give me a hand, give me hand, lend me a hand, can you help, help with, find my, can't find, cannot find, lost my, where did i put, sort out, set the table, setting the table, tidy, clean up, fold, laundry]
    target: mentioned
    duration: 60
    reply: "I will help {target}."
  - name: go_to
    phrases: [proceed to, make your way to, your way to, go to, go into, go in, go over to, go up to, go back to, go out to, go down to, go, head to, head over to, head into, head over, drive to, drive over to, drive into, drive, move to, get to, get over to, wait in, wait at, wait by, wait next to, stand next to, stand by, return to, back to, visit]
    general: true
    movement: true
    needs_place: true
    target: mentioned
    duration: 5
    reply: "I am going to {place}."
  - name: come
    phrases: [come here, come to me, come over, come over here, come, come back, i need you, where are you, find me, meet me, join me, over here]
    general: true
    movement: true
    target: mentioned
    steps:
      - {function: go_to, at: target, duration: 5}
    reply: "I am coming to {place}."
  - name: tell_time
    phrases: [what time, time is it, how late, current time, tell me time, tell me hour, what hour, know time, got time]
    answer: time
    reply: "I will tell you the time."
  - name: tell_date
    phrases: [what day, the date, what date, today's date, what month, what year, which day, day of the week, day is it, is it monday, is it tuesday, is it wednesday, is it thursday, is it friday, is it saturday, is it sunday, what's the date]
    answer: date
    reply: "I will tell you the date."
  - name: tell_schedule
    phrases: [schedule, agenda, calendar, timetable, planned, plans, any appointment, what am i doing, what is on, what's on, doing today, have today, have on today, got on today, do i have on, what do i have]
    answer: schedule
    target: mentioned
    reply: "I will tell you the schedule."
  - name: tell_weather
    phrases: [weather, rain, raining, forecast, umbrella, how cold, how warm, how hot, is it cold, is it warm, sunny, snow, snowing, windy, temperature outside]
    answer: weather
    reply: "I cannot tell the weather."
  - name: tell_location
    phrases: [where is, where are, where did, where has, have you seen, seen, where's, do you know where, whereabouts]
    answer: location
    target: mentioned
    reply: "I will tell you where they are."
