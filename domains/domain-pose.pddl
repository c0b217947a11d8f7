; exported by playpen from a run with seed 0
; action move: law robot-position:direction[robot-heading]
; action push: law object-position:direction[robot-heading]
; action turn-down: law robot-heading-angle:down
; action turn-up: law robot-heading-angle:up
; cells of 0.1 m; contact at 0.376 m (the push law's context, measured); floor radius 0.6 m
(define (domain playpen-pose-domain)
 (:requirements :strips :typing)
 (:types cell offset sector)
 (:predicates 
             (object-at ?c - cell)
             (robot-at ?o - offset)
             (facing ?s - sector)
             (cell-next ?c1 - cell ?s - sector ?c2 - cell)
             (offset-next ?o1 - offset ?s - sector ?o2 - offset)
             (contact ?o - offset ?s - sector)
             (sector-next ?s1 - sector ?s2 - sector)
 )
 (:action move
  :parameters ( ?o1 - offset ?o2 - offset ?s - sector)
  :precondition (and (robot-at ?o1) (facing ?s) (offset-next ?o1 ?s ?o2))
  :effect (and (not (robot-at ?o1)) (robot-at ?o2)))
 (:action turn-up
  :parameters ( ?s1 - sector ?s2 - sector)
  :precondition (and (facing ?s1) (sector-next ?s1 ?s2))
  :effect (and (not (facing ?s1)) (facing ?s2)))
 (:action turn-down
  :parameters ( ?s1 - sector ?s2 - sector)
  :precondition (and (facing ?s1) (sector-next ?s2 ?s1))
  :effect (and (not (facing ?s1)) (facing ?s2)))
 (:action push
  :parameters ( ?o - offset ?c1 - cell ?c2 - cell ?s - sector)
  :precondition (and (robot-at ?o) (contact ?o ?s) (facing ?s) (object-at ?c1) (cell-next ?c1 ?s ?c2))
  :effect (and (not (object-at ?c1)) (object-at ?c2)))
)
