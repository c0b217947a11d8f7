; exported by playpen from a run with seed 0
; action move: law robot-position:direction[robot-heading]
; action push: law object-position:direction[robot-heading]
; action turn-down: law robot-heading-angle:down
; action turn-up: law robot-heading-angle:up
; cells of 0.1 m; contact at 0.350 m (the push law's context, measured); floor radius 0.6 m
(define (domain playpen-pose-domain)
 (:requirements :strips :typing)
 (:types coord sector delta)
 (:predicates 
             (object-at ?x - coord ?y - coord)
             (robot-at ?x - coord ?y - coord)
             (facing ?s - sector)
             (sum ?a - coord ?d - delta ?b - coord)
             (heading-step ?s - sector ?dx - delta ?dy - delta)
             (sector-next ?a_0 - sector ?b_0 - sector)
             (contact-x ?x - coord ?s - sector)
             (contact-y ?y - coord ?s - sector)
             (free ?x - coord ?y - coord)
             (on-floor ?x - coord ?y - coord)
 )
 (:action move
  :parameters ( ?x1 - coord ?y1 - coord ?x2 - coord ?y2 - coord ?s - sector ?dx - delta ?dy - delta)
  :precondition (and (robot-at ?x1 ?y1) (facing ?s) (heading-step ?s ?dx ?dy) (sum ?x1 ?dx ?x2) (sum ?y1 ?dy ?y2) (free ?x2 ?y2))
  :effect (and (not (robot-at ?x1 ?y1)) (robot-at ?x2 ?y2)))
 (:action turn-up
  :parameters ( ?a_0 - sector ?b_0 - sector)
  :precondition (and (facing ?a_0) (sector-next ?a_0 ?b_0))
  :effect (and (not (facing ?a_0)) (facing ?b_0)))
 (:action turn-down
  :parameters ( ?a_0 - sector ?b_0 - sector)
  :precondition (and (facing ?a_0) (sector-next ?b_0 ?a_0))
  :effect (and (not (facing ?a_0)) (facing ?b_0)))
 (:action push
  :parameters ( ?rx - coord ?ry - coord ?x1 - coord ?y1 - coord ?x2 - coord ?y2 - coord ?s - sector ?dx - delta ?dy - delta)
  :precondition (and (robot-at ?rx ?ry) (contact-x ?rx ?s) (contact-y ?ry ?s) (object-at ?x1 ?y1) (facing ?s) (heading-step ?s ?dx ?dy) (sum ?x1 ?dx ?x2) (sum ?y1 ?dy ?y2) (on-floor ?x2 ?y2))
  :effect (and (not (object-at ?x1 ?y1)) (object-at ?x2 ?y2)))
)
