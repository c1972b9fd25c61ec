; libfoon's micro-level skill domain (issue 5): the robot skills that carry out
; one macro step (a FOON functional unit) of the two recipes, data/recipes/
; bloody_mary.txt and greek_salad.txt, for a one-armed robot at a table.
;
; Vocabulary: the same object-centred predicates as the Bullet perception
; (include/foon/sim/bullet_perceiver.hpp) and the macro translator:
;   (on A B)     B rests on A (A a cell, an item, or air: (on X air) = nothing on X)
;   (under B A)  B rests on or is inside A (the inverse of on and in, kept
;                alongside them)
;   (in C X)     X is inside C (C an item or the hand; (in C air) = no object in C,
;                (in hand air) = the hand is empty). Ingredients (vodka, salt) are
;                inside containers as (in C vodka); (in C air) is about objects
;                only, as in the perception.
; The table is a grid of cells of three sizes (small, long, wide); an item goes
; only onto a free cell of its own size. `air` and `hand` are constants.
;
; Helper predicates keep goals free of existentials (Fast Downward compiles
; those to axioms, which lmcut rejects): (on-table X) = X rests on some cell,
; maintained by pick and place; (clutter-free B) = nothing but food rests on
; the item B (a board holds several food items at once). Items are set down
; on cells, on boards (food) and into containers (food); the skills never
; stack one item on another, but they unstack what a scene stacked.
; Static role predicates come from the scene: container, shaker, board,
; cutter (knife), stirrer (spoon), food (tomato, cucumber, celery).
(define (domain foon-micro)
  (:requirements :strips :typing :negative-preconditions :equality :disjunctive-preconditions)
  (:types cell item ingredient virtual - object
          small-cell long-cell wide-cell - cell
          small-item long-item wide-item - item)
  (:constants air hand - virtual)
  (:predicates
    (on ?a - object ?b - object) ; ?b rests on ?a (a cell or an item); (on ?a air): nothing on ?a
    (under ?b - object ?a - object) ; ?b rests on or is inside ?a (inverse of on / in)
    (in ?c - object ?x - object) ; ?x is inside ?c (a container or the hand); (in ?c air): no object in ?c
    (on-table ?x - item) ; ?x rests directly on some cell of the table
    (clutter-free ?b - item) ; nothing but food rests on ?b (a board, or an item unstacked)
    (is-upright ?x - item) ; ?x stands as it is described (not tipped onto its side)
    (is-mixed ?c - item) ; the contents of container ?c have been stirred or mixed together
    (is-sliced ?x - item) ; ?x has been cut into slices
    (is-diced ?x - item) ; ?x has been cut into cubes
    (is-chopped ?x - item) ; ?x has been cut into pieces
    (container ?x - item) ; static: ?x is open-topped or has an opening (things can be in it)
    (shaker ?x - item) ; static: ?x is a shaker (sprinkles its contents, keeps them)
    (board ?x - item) ; static: ?x is a cutting board (several food items may rest on it)
    (cutter ?x - item) ; static: ?x is a knife
    (stirrer ?x - item) ; static: ?x is a spoon
    (food ?x - item) ; static: ?x is a food item (may be put on a board, cut)
  )

  ; Pick ?x from the top of the cell ?c: nothing on ?x, the hand empty.
  (:action pick-from-cell
    :parameters (?x - item ?c - cell)
    :precondition (and (on ?c ?x) (on ?x air) (in hand air))
    :effect (and (in hand ?x) (under ?x hand) (on ?c air)
                 (not (on ?c ?x)) (not (under ?x ?c)) (not (in hand air)) (not (on-table ?x))))

  ; Pick ?x from the top of the item ?b it rests on (not food from a board:
  ; that is pick-from-board). ?b is then free on top and clutter-free.
  (:action pick-from-object
    :parameters (?x - item ?b - item)
    :precondition (and (on ?b ?x) (on ?x air) (in hand air)
                       (or (not (board ?b)) (not (food ?x))))
    :effect (and (in hand ?x) (under ?x hand) (on ?b air) (clutter-free ?b)
                 (not (on ?b ?x)) (not (under ?x ?b)) (not (in hand air))))

  ; Pick the food item ?x from the board ?b; other food may remain on ?b, so
  ; ?b does not become free on top.
  (:action pick-from-board
    :parameters (?x - item ?b - item)
    :precondition (and (board ?b) (food ?x) (on ?b ?x) (on ?x air) (in hand air))
    :effect (and (in hand ?x) (under ?x hand)
                 (not (on ?b ?x)) (not (under ?x ?b)) (not (in hand air))))

  ; Place the held small item ?x onto the free small cell ?c.
  (:action place-small
    :parameters (?x - small-item ?c - small-cell)
    :precondition (and (in hand ?x) (on ?c air))
    :effect (and (on ?c ?x) (under ?x ?c) (on-table ?x) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (on ?c air))))

  ; Place the held long item ?x onto the free long cell ?c.
  (:action place-long
    :parameters (?x - long-item ?c - long-cell)
    :precondition (and (in hand ?x) (on ?c air))
    :effect (and (on ?c ?x) (under ?x ?c) (on-table ?x) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (on ?c air))))

  ; Place the held wide item ?x onto the free wide cell ?c.
  (:action place-wide
    :parameters (?x - wide-item ?c - wide-cell)
    :precondition (and (in hand ?x) (on ?c air))
    :effect (and (on ?c ?x) (under ?x ?c) (on-table ?x) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (on ?c air))))

  ; Place the held food item ?x onto the board ?b, which may already hold
  ; other food but nothing else (the tomato onto the cutting board).
  (:action place-on-board
    :parameters (?x - item ?b - item)
    :precondition (and (in hand ?x) (food ?x) (board ?b) (clutter-free ?b) (not (= ?x ?b)))
    :effect (and (on ?b ?x) (under ?x ?b) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (on ?b air))))

  ; Put the held food item ?x into the upright wide container ?c, free on
  ; top (the diced tomato into the mixing bowl). Only food goes into containers.
  (:action place-in-container
    :parameters (?x - item ?c - wide-item)
    :precondition (and (in hand ?x) (food ?x) (container ?c) (is-upright ?c) (on ?c air) (not (= ?x ?c)))
    :effect (and (in ?c ?x) (under ?x ?c) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (in ?c air))))

  ; Insert the held long food item ?x upright into the upright small
  ; container ?c, free on top (the celery stick into the drinking glass).
  (:action insert
    :parameters (?x - long-item ?c - small-item)
    :precondition (and (in hand ?x) (food ?x) (container ?c) (is-upright ?c) (on ?c air))
    :effect (and (in ?c ?x) (under ?x ?c) (in hand air)
                 (not (in hand ?x)) (not (under ?x hand)) (not (in ?c air))))

  ; Pour the ingredient ?i from the held upright container ?s (not a
  ; shaker: that is sprinkle) into the upright container ?t standing on the
  ; table with nothing on it; ?i moves.
  (:action pour
    :parameters (?s - item ?t - item ?i - ingredient)
    :precondition (and (in hand ?s) (container ?s) (not (shaker ?s)) (is-upright ?s) (in ?s ?i)
                       (container ?t) (is-upright ?t) (on ?t air) (on-table ?t) (not (= ?s ?t)))
    :effect (and (in ?t ?i) (under ?i ?t) (not (in ?s ?i)) (not (under ?i ?s))))

  ; Sprinkle the ingredient ?i from the held upright shaker ?s into the
  ; upright container ?t with nothing on it; the shaker keeps its contents.
  (:action sprinkle
    :parameters (?s - item ?t - item ?i - ingredient)
    :precondition (and (in hand ?s) (shaker ?s) (is-upright ?s) (in ?s ?i)
                       (container ?t) (is-upright ?t) (on ?t air) (on-table ?t) (not (= ?s ?t)))
    :effect (and (in ?t ?i) (under ?i ?t)))

  ; Stir (or mix) the contents of the upright container ?c, free on top and
  ; on the table, with the held spoon ?s.
  (:action stir
    :parameters (?s - item ?c - item)
    :precondition (and (in hand ?s) (stirrer ?s) (container ?c) (is-upright ?c) (on ?c air) (on-table ?c))
    :effect (and (is-mixed ?c)))

  ; Slice the food ?x lying on the board ?b with the held knife ?k.
  (:action slice
    :parameters (?k - item ?x - item ?b - item)
    :precondition (and (in hand ?k) (cutter ?k) (board ?b) (food ?x) (on ?b ?x))
    :effect (and (is-sliced ?x)))

  ; Dice the food ?x lying on the board ?b with the held knife ?k.
  (:action dice
    :parameters (?k - item ?x - item ?b - item)
    :precondition (and (in hand ?k) (cutter ?k) (board ?b) (food ?x) (on ?b ?x))
    :effect (and (is-diced ?x)))

  ; Chop the food ?x lying on the board ?b with the held knife ?k.
  (:action chop
    :parameters (?k - item ?x - item ?b - item)
    :precondition (and (in hand ?k) (cutter ?k) (board ?b) (food ?x) (on ?b ?x))
    :effect (and (is-chopped ?x)))

  ; Turn the tipped item ?x on its cell upright (the hand must be empty and
  ; nothing may rest on ?x): a glass lying on its side before pouring into it.
  (:action rotate
    :parameters (?x - item)
    :precondition (and (in hand air) (on ?x air) (on-table ?x) (not (is-upright ?x)))
    :effect (and (is-upright ?x)))
)
