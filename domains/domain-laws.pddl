; exported by playpen from a run with seed 0
; action mean-index-down: law mean-index:down
; action mean-index-up: law mean-index:up
; action min-distance-down: law min-distance:down
; action object-position-direction-robot-heading: law object-position:direction[robot-heading]
(define (domain playpen-laws-domain)
 (:requirements :strips :typing)
 (:types mean-index-region min-distance-region)
 (:predicates 
             (mean-index-in ?r - mean-index-region)
             (mean-index-below-0 ?r - mean-index-region)
             (mean-index-from-0 ?r - mean-index-region)
             (mean-index-below-1 ?r - mean-index-region)
             (mean-index-from-1 ?r - mean-index-region)
             (mean-index-below-2 ?r - mean-index-region)
             (mean-index-from-2 ?r - mean-index-region)
             (mean-index-below-3 ?r - mean-index-region)
             (mean-index-from-3 ?r - mean-index-region)
             (mean-index-below-4 ?r - mean-index-region)
             (mean-index-from-4 ?r - mean-index-region)
             (mean-index-below-5 ?r - mean-index-region)
             (mean-index-from-5 ?r - mean-index-region)
             (mean-index-below-6 ?r - mean-index-region)
             (mean-index-from-6 ?r - mean-index-region)
             (mean-index-below-7 ?r - mean-index-region)
             (mean-index-from-7 ?r - mean-index-region)
             (min-distance-in ?r_0 - min-distance-region)
             (min-distance-below-0 ?r_0 - min-distance-region)
             (min-distance-from-0 ?r_0 - min-distance-region)
             (min-distance-below-1 ?r_0 - min-distance-region)
             (min-distance-from-1 ?r_0 - min-distance-region)
             (mean-index-up-to ?a - mean-index-region ?b - mean-index-region)
             (mean-index-down-to ?a - mean-index-region ?b - mean-index-region)
             (min-distance-down-to ?a_0 - min-distance-region ?b_0 - min-distance-region)
             (ran-object-position-direction-robot-heading)
 )
 (:action mean-index-up
  :parameters ( ?src - mean-index-region ?dst - mean-index-region)
  :precondition (and (mean-index-in ?src) (mean-index-up-to ?src ?dst) (mean-index-below-6 ?src) (mean-index-from-0 ?src))
  :effect (and (not (mean-index-in ?src)) (mean-index-in ?dst)))
 (:action mean-index-down
  :parameters ( ?src - mean-index-region ?dst - mean-index-region)
  :precondition (and (mean-index-in ?src) (mean-index-down-to ?src ?dst) (mean-index-below-7 ?src) (mean-index-from-2 ?src))
  :effect (and (not (mean-index-in ?src)) (mean-index-in ?dst)))
 (:action min-distance-down
  :parameters ( ?src_0 - min-distance-region ?dst_0 - min-distance-region ?in-mean-index - mean-index-region)
  :precondition (and (min-distance-in ?src_0) (min-distance-down-to ?src_0 ?dst_0) (mean-index-in ?in-mean-index) (min-distance-from-1 ?src_0) (mean-index-below-4 ?in-mean-index) (mean-index-from-3 ?in-mean-index))
  :effect (and (not (min-distance-in ?src_0)) (min-distance-in ?dst_0)))
 (:action object-position-direction-robot-heading
  :parameters ( ?in-mean-index - mean-index-region ?in-min-distance - min-distance-region)
  :precondition (and (mean-index-in ?in-mean-index) (min-distance-in ?in-min-distance) (min-distance-below-0 ?in-min-distance) (mean-index-below-5 ?in-mean-index) (mean-index-from-1 ?in-mean-index))
  :effect (and (ran-object-position-direction-robot-heading)))
)
