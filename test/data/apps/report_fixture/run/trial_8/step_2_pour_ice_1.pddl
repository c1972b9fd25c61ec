(define (problem step_2) (:domain micro))
